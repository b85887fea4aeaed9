#include "image.h"

#include <png.h>

#include <algorithm>
#include <cmath>

namespace brdf::render {

uint8_t srgb8(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<uint8_t>(std::lround(s * 255.0));
}

std::array<uint8_t, 3> heat_color(double t) {
  static constexpr double kStops[][3] = {
      {0, 0, 0}, {0, 0, 255}, {255, 0, 0}, {255, 255, 0}, {255, 255, 255}};
  constexpr int kSegments = 4;
  const double x = std::clamp(t, 0.0, 1.0) * kSegments;
  const int i = std::min(static_cast<int>(x), kSegments - 1);
  const double f = x - i;
  std::array<uint8_t, 3> c;
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<uint8_t>(std::lround(kStops[i][k] + f * (kStops[i + 1][k] - kStops[i][k])));
  return c;
}

std::string encode_png(const Image8& image, std::string& error) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const png_int_32 stride = 3 * image.width;
  // The first call gives the size, the second writes.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgb.data(), stride, nullptr)) {
    error = std::string("PNG encoding failed: ") + png.message;
    png_image_free(&png);
    return {};
  }
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgb.data(), stride, nullptr)) {
    error = std::string("PNG encoding failed: ") + png.message;
    png_image_free(&png);
    return {};
  }
  bytes.resize(size);
  return bytes;
}

Image8 decode_png_file(const std::string& path, std::string& error) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  Image8 img;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    error = path + ": cannot read a PNG image (" + png.message + ")";
    png_image_free(&png);
    return {};
  }
  png.format = PNG_FORMAT_RGB;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr)) {
    error = path + ": cannot decode the PNG image (" + png.message + ")";
    png_image_free(&png);
    return {};
  }
  return img;
}

}  // namespace brdf::render
