// Pixels to PNG and back: sRGB encoding, the error colour scale, the
// encoder and the decoder.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace brdf::render {

// 8-bit RGB, row-major, 3 bytes a pixel.
struct Image8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

// A linear intensity clamped to [0, 1], sRGB-encoded, in 8 bits.
uint8_t srgb8(double linear);

// The heat map's colour for t in [0, 1]: black, blue, red, yellow, white.
std::array<uint8_t, 3> heat_color(double t);

// The PNG file of the image (libpng's simplified API); empty on failure,
// with the reason in error.
std::string encode_png(const Image8& image, std::string& error);

// The 8-bit RGB image of a PNG file; empty on failure, with the reason
// (naming the file) in error.
Image8 decode_png_file(const std::string& path, std::string& error);

}  // namespace brdf::render
