// A PNG encoder for rendered frames: 8-bit grey, grey-alpha, RGB or RGBA pixels to the bytes
// of a PNG file, through libpng.
//
// vtkPNGWriter leaves libpng's adaptive row filtering on (every filter tried on every row),
// which took about 21 ms of CPU for a 1280×720 frame, two thirds of it in the filter choice.
// Frames are mostly flat colour: the "up" filter on every row (PNG_FILTER_UP: a row equal to the
// one above becomes zeros) and zlib's run-length strategy (Z_RLE) encode one in about 5 ms, into a
// file about 20 % smaller. The pixels are the same; only the file's bytes differ. The rows go to
// libpng as they are (a dropped alpha is its "filler"), the file to the sink as libpng writes it,
// in IDAT chunks of up to 128 KiB: a frame is never held whole beside the pixels.
//
// Its timings, before and after libpng replaced our own deflate: png_encode.cpp.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace csph::render {

// Where the encoded bytes go, in order; it may be called many times for one image.
using PngSink = std::function<void(const unsigned char* bytes, std::size_t size)>;

// Encodes `height` rows of `width` pixels of `in_channels` bytes (1–4), the bottom row first
// (VTK's and OpenGL's order) when `bottom_up`, and stores the first `out_channels`
// (1 ≤ out ≤ in) of each pixel: in 4, out 3 drops the alpha of an RGBA read-back. `level`:
// zlib's 0–9 (clamped; see above for what it changes). Throws std::invalid_argument on a bad size
// or channel count, std::runtime_error if libpng fails, and whatever `sink` throws.
void encode_png(const unsigned char* pixels, int width, int height, int in_channels, int out_channels,
                bool bottom_up, int level, const PngSink& sink);

}  // namespace csph::render
