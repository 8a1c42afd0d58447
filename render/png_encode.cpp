// PNG encoding with the "up" filter and zlib's run-length strategy (see png_encode.h).
#include "render/png_encode.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace csph::render {

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  out.append(b, 4);
}

// A chunk: length, type, data, CRC of type and data.
void put_chunk(std::string& out, const char* type, const unsigned char* data, std::size_t size) {
  put_u32(out, std::uint32_t(size));
  const std::size_t at = out.size();
  out.append(type, 4);
  if (size > 0) out.append(reinterpret_cast<const char*>(data), size);
  const auto* typed = reinterpret_cast<const Bytef*>(out.data() + at);
  put_u32(out, std::uint32_t(crc32(0L, typed, uInt(size + 4))));
}

// The scanlines as PNG stores them, into `rows`: top row first, each row a filter byte then
// the row. Row 0 is unfiltered; every later row is "up" (its byte-wise difference from the row
// above).
void filter_rows(const unsigned char* pixels, int width, int height, int channels, bool bottom_up,
                 std::vector<unsigned char>& rows) {
  const std::size_t stride = std::size_t(width) * channels;
  rows.resize((stride + 1) * std::size_t(height));
  auto source = [&](int r) { return pixels + stride * std::size_t(bottom_up ? height - 1 - r : r); };
  for (int r = 0; r < height; ++r) {
    unsigned char* row = &rows[(stride + 1) * std::size_t(r)];
    const unsigned char* cur = source(r);
    row[0] = r == 0 ? 0 : 2;
    if (r == 0) {
      std::copy(cur, cur + stride, row + 1);
      continue;
    }
    const unsigned char* above = source(r - 1);
    for (std::size_t k = 0; k < stride; ++k) row[1 + k] = static_cast<unsigned char>(cur[k] - above[k]);
  }
}

// zlib's stream of `raw` into `out`.
void deflate_into(const std::vector<unsigned char>& raw, int level, std::vector<unsigned char>& out) {
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, 15, 8, Z_RLE) != Z_OK) throw std::runtime_error("zlib: deflateInit2 failed");
  out.resize(deflateBound(&z, uLong(raw.size())));
  z.next_in = const_cast<Bytef*>(raw.data());
  z.avail_in = uInt(raw.size());
  z.next_out = out.data();
  z.avail_out = uInt(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("zlib: deflate failed");
}

}  // namespace

std::string encode_png(const unsigned char* pixels, int width, int height, int channels, bool bottom_up,
                       int level) {
  if (width <= 0 || height <= 0 || width > (1 << 20) || height > (1 << 20))
    throw std::invalid_argument("PNG size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is not a positive image size");
  if (channels < 1 || channels > 4)
    throw std::invalid_argument("PNG of " + std::to_string(channels) + " channels: expected 1 to 4");
  static constexpr unsigned char kColourType[5] = {0, 0, 4, 2, 6};  // grey, grey-alpha, RGB, RGBA
  // Kept from frame to frame: fresh buffers of a frame's size (megabytes) cost page faults,
  // about a millisecond of system time a frame.
  thread_local std::vector<unsigned char> rows, idat;
  filter_rows(pixels, width, height, channels, bottom_up, rows);
  deflate_into(rows, std::clamp(level, 0, 9), idat);
  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put_u32(ihdr, std::uint32_t(width));
  put_u32(ihdr, std::uint32_t(height));
  ihdr += char(8);                      // bits per channel
  ihdr += char(kColourType[channels]);
  ihdr.append(3, '\0');                 // deflate, adaptive filter set, no interlace
  put_chunk(out, "IHDR", reinterpret_cast<const unsigned char*>(ihdr.data()), ihdr.size());
  put_chunk(out, "IDAT", idat.data(), idat.size());
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

}  // namespace csph::render
