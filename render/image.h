// ovoid::render::Image — an 8-bit RGB image, rows top to bottom; PNG encoding and decoding through
// stb_image_write / stb_image (Debian's libstb); the tolerant comparison used by golden tests; and
// the pure image operations of the contact sheet (shrinking, tiling).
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

/// The image reduced by an integer factor >= 1: each factor × factor block of pixels averaged per
/// channel, rounded to nearest; blocks cut by the right or bottom edge average the pixels they
/// hold. The result is ceil(width / factor) × ceil(height / factor). Throws std::invalid_argument
/// for factor < 1.
Image shrink(const Image& image, int factor);

/// How tile_images lays out its grid.
struct TileLayout {
  int columns = 6;  ///< >= 1; fewer when there are fewer tiles
  int border = 2;   ///< pixels around and between tiles, >= 0
  std::array<std::uint8_t, 3> border_color{96, 96, 96};
  std::array<std::uint8_t, 3> empty_color{255, 255, 255};  ///< cells of the last row left empty
};

/// The tiles, all of one size w × h, in a grid row by row (tile i at row i / c, column i % c, with
/// c = min(columns, tiles)): the image is c·w + (c+1)·border wide and r·h + (r+1)·border high,
/// r = ceil(tiles / c); tile i's top left pixel is at (border + (i % c)(w + border),
/// border + (i / c)(h + border)). No tiles: an empty image. Throws std::invalid_argument for tiles
/// of different sizes, columns < 1 or border < 0.
Image tile_images(const std::vector<Image>& tiles, const TileLayout& layout = {});

/// When two images count as the same: the one rule of the golden-image tests
/// (tests/render/golden.h) and of `ovoid render --compare`. A pixel differs when one of its
/// channels is more than `channel_levels` 8-bit levels away from the reference's; the images match
/// when they have the same size and at most `max_differing_fraction` of the pixels differ.
struct ImageTolerance {
  /// 8-bit levels: llvmpipe's results differ by a level or two between Mesa builds and CPU
  /// features (its rasteriser picks SIMD paths at run time).
  int channel_levels = 3;
  /// Fraction of the pixels, in [0, 1]: edge pixels where a triangle's coverage flips under
  /// rounding.
  double max_differing_fraction = 0.005;
};

/// Per-pixel comparison of two images of the same size.
struct ImageComparison {
  bool same_size;
  int max_channel_difference;  ///< over all pixels and channels, 0..255
  long differing_pixels;       ///< pixels with some channel differing by more than the tolerance
  double differing_fraction;   ///< differing_pixels / pixel count
  /// The expected image dimmed (faded to light grey), with the differing pixels in magenta; for
  /// images of different sizes, the actual image.
  Image diff;
  /// same_size and differing_fraction <= the tolerance's max_differing_fraction.
  bool matches = false;
};

/// Compares actual with expected under the tolerance (see ImageTolerance).
ImageComparison compare_images(const Image& actual, const Image& expected,
                               const ImageTolerance& tolerance);

/// compare_images with channel_tolerance levels and no differing pixel allowed.
ImageComparison compare_images(const Image& actual, const Image& expected, int channel_tolerance);

/// True for a pixel of an ImageComparison::diff that marks a difference (magenta), false for the
/// dimmed reference (grey, every channel >= 128).
bool is_diff_highlight(const std::array<std::uint8_t, 3>& pixel);

}  // namespace ovoid::render
