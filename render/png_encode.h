// A PNG encoder for rendered frames: 8-bit grey, grey-alpha, RGB or RGBA pixels to the bytes
// of a PNG file.
//
// vtkPNGWriter leaves libpng's adaptive row filtering on (every filter tried on every row),
// which took about 21 ms of CPU for a 1280×720 frame, two thirds of it in the filter choice.
// Frames are mostly flat colour: the "up" filter on every row (a row equal to the one above
// becomes zeros) and zlib's run-length strategy encode one in about 5 ms, into a file about
// 20 % smaller. The pixels are the same; only the file's bytes differ.
#pragma once

#include <string>

namespace csph::render {

// `pixels`: `height` rows of `width` × `channels` bytes (channels 1–4), the bottom row first
// (VTK's image order) when `bottom_up`. `level`: zlib's 0–9. Throws std::invalid_argument on
// a bad size or channel count, std::runtime_error if zlib fails.
std::string encode_png(const unsigned char* pixels, int width, int height, int channels, bool bottom_up,
                       int level = 2);

}  // namespace csph::render
