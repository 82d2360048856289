// ovoid::render::Image — an 8-bit RGB image, rows top to bottom; PNG encoding and decoding through
// stb_image_write / stb_image (Debian's libstb); and the tolerant comparison used by golden tests.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ovoid::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes, row-major, top row first

  std::array<std::uint8_t, 3> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// The PNG bytes of the image (zlib level 8, stb's default filter choice; deterministic).
std::vector<std::uint8_t> encode_png(const Image& image);
/// Writes the PNG; throws InputError naming the path when it cannot be written.
void write_png(const std::string& path, const Image& image);
/// Reads an RGB or RGBA PNG (alpha dropped); throws InputError naming the path.
Image read_png(const std::string& path);

/// Per-pixel comparison of two images of the same size.
struct ImageComparison {
  bool same_size;
  int max_channel_difference;  ///< over all pixels and channels, 0..255
  long differing_pixels;       ///< pixels with some channel differing by more than the tolerance
  double differing_fraction;   ///< differing_pixels / pixel count
  /// The expected image faded to grey, with the differing pixels in magenta (for a failing test).
  Image diff;
};

/// Compares actual with expected; channel_tolerance in 8-bit levels.
ImageComparison compare_images(const Image& actual, const Image& expected, int channel_tolerance);

}  // namespace ovoid::render
