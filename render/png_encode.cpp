// PNG encoding through libpng: the "up" filter on every row, zlib's run-length strategy, streamed
// to the sink (see png_encode.h).
//
// Until issue 34 (item 7) this file held its own PNG writer: at level 1 our own deflate stream
// (one block of the fixed Huffman codes, runs at distance 1), at the others zlib's. Measured on
// three 1280×720 frames of media/ (ball_plate_velocity, rod_velocity_mid, rod_stress_mid), RGBA
// read back bottom-up and stored as RGB as a run's frames are, the minimum of 200 encodings in one
// process (a throwaway program with both encoders, g++ -O3, on two cores busy with a validation
// run and another build):
//                      before, level 1    before, level 2    libpng, level 1 (or 2, 6, 9)
//   ms a frame         1.2–1.6            4.5–5.1            5.2–6.1
//   bytes a frame      83–105 kB          61–80 kB           61–80 kB (level 2's, ±1 byte)
// With Z_RLE every zlib level from 1 to 9 runs the same run-length matcher (deflate_rle): the
// level changes neither the time nor the bytes (checked at 1, 2, 6, 9); level 0 stores (2.8 MB,
// 3.1 ms). So a run's frames (level 1) now cost about 4 ms more a PNG than with our own deflate,
// for files about a quarter smaller. Reusing libpng's allocations from image to image (a
// thread-local free list through png_create_write_struct_2) saved 0.1–0.7 ms: not kept.
//
// libpng reports an error through its error handler, which must not return: on_error keeps the
// message and longjmps back to the setjmp in write_rows, which holds no object with a destructor.
// The sink's exceptions are caught in the write callback and rethrown once libpng has been left
// and its structures freed.
#include "render/png_encode.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace csph::render {

namespace {

// What the callbacks need: the sink, and what went wrong (libpng's message or the sink's exception).
struct Io {
  const PngSink* sink = nullptr;
  std::exception_ptr sink_error;
  char message[256] = {};
};

void on_error(png_structp png, png_const_charp msg) {
  Io* io = static_cast<Io*>(png_get_error_ptr(png));
  if (io && msg) {
    std::size_t n = 0;
    for (; msg[n] && n + 1 < sizeof io->message; ++n) io->message[n] = msg[n];
    io->message[n] = '\0';
  }
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, png_size_t size) {
  Io* io = static_cast<Io*>(png_get_io_ptr(png));
  bool failed = false;
  try {
    (*io->sink)(data, size);
  } catch (...) {
    io->sink_error = std::current_exception();
    failed = true;
  }
  if (failed) png_error(png, "the PNG's sink failed");  // outside the handler: nothing left to unwind
}

void on_flush(png_structp) {}

// A row converted when libpng cannot take the pixels as they are (fewer channels out than in,
// other than a dropped last channel); kept from image to image.
thread_local std::vector<unsigned char> t_row;

// A dropped last channel (RGBA → RGB, grey-alpha → grey) is libpng's "filler" on writing.
bool filler(int in, int out) { return in == out + 1 && (out == 1 || out == 3); }
bool direct(int in, int out) { return in == out || filler(in, out); }

// The IDAT chunks' size: libpng writes a chunk each time its deflate buffer fills (8 KiB by
// default; larger, fewer calls of the sink and fewer chunk headers).
constexpr std::size_t kIdatBytes = 1u << 17;

// Writes the image; false if libpng failed (io->message, io->sink_error say why). No object with
// a destructor lives here: a longjmp back to the setjmp must skip none.
bool write_rows(png_structp png, png_infop info, Io* io, const unsigned char* pixels, int width, int height,
                int in, int out, bool bottom_up, int level) {
  if (setjmp(png_jmpbuf(png))) return false;
  static constexpr int kColourType[5] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                         PNG_COLOR_TYPE_RGB_ALPHA};
  png_set_write_fn(png, io, on_write, on_flush);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, kColourType[out], PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, std::clamp(level, 0, 9));
  png_set_compression_strategy(png, Z_RLE);
  png_set_compression_buffer_size(png, kIdatBytes);
  png_write_info(png, info);
  // The rows go in as they are with the filler; other reductions are copied into t_row first.
  if (filler(in, out)) png_set_filler(png, 0, PNG_FILLER_AFTER);
  const bool as_they_are = direct(in, out);
  const std::size_t in_stride = std::size_t(width) * std::size_t(in);
  auto source = [&](int r) { return pixels + in_stride * std::size_t(bottom_up ? height - 1 - r : r); };
  for (int r = 0; r < height; ++r) {
    const unsigned char* src = source(r);
    if (as_they_are) {
      png_write_row(png, src);
      continue;
    }
    unsigned char* d = t_row.data();
    for (int x = 0; x < width; ++x, src += in, d += out)
      for (int c = 0; c < out; ++c) d[c] = src[c];
    png_write_row(png, t_row.data());
  }
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

void encode_png(const unsigned char* pixels, int width, int height, int in_channels, int out_channels,
                bool bottom_up, int level, const PngSink& sink) {
  if (width <= 0 || height <= 0 || width > (1 << 20) || height > (1 << 20))
    throw std::invalid_argument("PNG size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is not a positive image size");
  if (in_channels < 1 || in_channels > 4 || out_channels < 1 || out_channels > in_channels)
    throw std::invalid_argument("PNG of " + std::to_string(out_channels) + " channels from pixels of " +
                                std::to_string(in_channels) + ": expected 1 ≤ out ≤ in ≤ 4");
  const std::size_t row = std::size_t(width) * std::size_t(out_channels);
  if (!direct(in_channels, out_channels) && t_row.size() < row) t_row.resize(row);  // before libpng: may throw
  Io io;
  io.sink = &sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &io, on_error, on_warning);
  if (!png) throw std::runtime_error("libpng: png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: png_create_info_struct failed");
  }
  const bool ok = write_rows(png, info, &io, pixels, width, height, in_channels, out_channels, bottom_up, level);
  png_destroy_write_struct(&png, &info);
  if (ok) return;
  if (io.sink_error) std::rethrow_exception(io.sink_error);
  throw std::runtime_error(std::string("libpng: ") + (io.message[0] ? io.message : "writing the PNG failed"));
}

}  // namespace csph::render
