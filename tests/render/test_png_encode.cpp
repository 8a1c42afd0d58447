// The PNG encoder (render/png_encode.h, libpng): levels 1 and 2 (a run's frames, figures), every channel layout, decoded
// by libpng (through vtkPNGReader) to exactly the pixels encoded. libpng checks the zlib stream's
// Adler-32 and every chunk's CRC, so a wrong checksum fails the read.
#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

#include "render/png_encode.h"
#include "render_test_support.h"

using namespace csph::render;
using namespace csph::render::test;

namespace {

// Pixels of `channels` bytes, bottom row first: flat areas (long runs, also across rows and
// longer than deflate's longest match of 258), short runs of 1 to 4, and noise.
std::vector<unsigned char> test_pixels(int w, int h, int channels, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<unsigned char> px(std::size_t(w) * h * channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        unsigned char v;
        if (y < h / 3) v = 255;                                         // flat
        else if (y < 2 * h / 3) v = static_cast<unsigned char>((x / (1 + (y % 4))) * 37 + c * 91);  // short runs
        else v = static_cast<unsigned char>(rng());                    // noise
        px[(std::size_t(y) * w + x) * channels + c] = v;
      }
  return px;
}

Image encode_and_read(const std::vector<unsigned char>& px, int w, int h, int in, int out, int level,
                      const fs::path& file) {
  std::string bytes;
  encode_png(px.data(), w, h, in, out, true, level,
             [&](const unsigned char* b, std::size_t n) { bytes.append(reinterpret_cast<const char*>(b), n); });
  std::FILE* f = std::fopen(file.c_str(), "wb");
  REQUIRE(f);
  REQUIRE(std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size());
  std::fclose(f);
  return read_png(file);
}

}  // namespace

TEST_CASE("PNG encoder: levels 1 and 2 give back exactly the pixels, in every layout", "[render][png]") {
  const fs::path dir = temp_dir("png_encode");
  struct Layout {
    int in, out;
  };
  for (int level : {1, 2}) {
    for (Layout l : {Layout{4, 3}, Layout{3, 3}, Layout{1, 1}, Layout{4, 4}}) {
      for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 7}, std::pair{333, 97}, std::pair{1280, 40}}) {
        INFO("level " << level << ", " << l.in << " → " << l.out << " channels, " << w << "×" << h);
        const auto px = test_pixels(w, h, l.in, unsigned(w * h + l.in));
        const Image img = encode_and_read(px, w, h, l.in, l.out, level, dir / "t.png");
        REQUIRE(img.width == w);
        REQUIRE(img.height == h);
        REQUIRE(img.channels == l.out);
        long wrong = 0;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x)
            for (int c = 0; c < l.out; ++c)
              wrong += img.at(x, y)[c] != px[(std::size_t(y) * w + x) * l.in + c];
        CHECK(wrong == 0);
      }
    }
  }
}

TEST_CASE("PNG encoder: a frame larger than one IDAT chunk, of one colour and of noise", "[render][png]") {
  // 2000 × 1000 RGB of noise is 6 MB of deflate output: many IDAT chunks.
  const fs::path dir = temp_dir("png_encode_big");
  const int w = 2000, h = 1000;
  for (int level : {1, 2}) {
    std::vector<unsigned char> noise(std::size_t(w) * h * 4), flat(std::size_t(w) * h * 4, 200);
    std::mt19937 rng(7);
    for (auto& v : noise) v = static_cast<unsigned char>(rng());
    for (const auto* px : {&noise, &flat}) {
      INFO("level " << level << (px == &noise ? ", noise" : ", flat"));
      const Image img = encode_and_read(*px, w, h, 4, 3, level, dir / "big.png");
      REQUIRE(img.width == w);
      long wrong = 0;
      for (std::size_t i = 0; i < std::size_t(w) * h; ++i)
        for (int c = 0; c < 3; ++c) wrong += img.data[3 * i + c] != (*px)[4 * i + c];
      CHECK(wrong == 0);
    }
  }
}

TEST_CASE("PNG encoder: refuses what is not an image", "[render][png]") {
  const unsigned char px[4] = {0, 0, 0, 0};
  auto none = [](const unsigned char*, std::size_t) {};
  CHECK_THROWS_AS(encode_png(px, 0, 1, 3, 3, true, 1, none), std::invalid_argument);
  CHECK_THROWS_AS(encode_png(px, 1, 1, 3, 4, true, 1, none), std::invalid_argument);
  CHECK_THROWS_AS(encode_png(px, 1, 1, 5, 3, true, 2, none), std::invalid_argument);
}
