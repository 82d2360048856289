#include "render/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "core/error.h"

namespace ovoid::render {
namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  std::vector<std::uint8_t> png;
  if (image.width <= 0 || image.height <= 0) return png;
  stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 3, image.rgb.data(),
                         image.width * 3);
  return png;
}

void write_png(const std::string& path, const Image& image) {
  const std::vector<std::uint8_t> png = encode_png(image);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  if (png.empty() || !out) throw InputError(path + ": cannot write the PNG image");
}

Image read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw InputError(path + ": cannot read");
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()),
                                                &width, &height, &channels, 3);
  if (pixels == nullptr) throw InputError(path + ": not a readable PNG image");
  Image image{
      width, height,
      std::vector<std::uint8_t>(pixels, pixels + static_cast<std::size_t>(width) * height * 3)};
  stbi_image_free(pixels);
  return image;
}

Image shrink(const Image& image, int factor) {
  if (factor < 1) throw std::invalid_argument("shrink: factor must be >= 1");
  Image out{(image.width + factor - 1) / factor, (image.height + factor - 1) / factor, {}};
  out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const int x1 = std::min(image.width, (x + 1) * factor),
                y1 = std::min(image.height, (y + 1) * factor);
      long sum[3] = {0, 0, 0};
      long count = 0;
      for (int v = y * factor; v < y1; ++v) {
        for (int u = x * factor; u < x1; ++u) {
          const std::size_t i = (static_cast<std::size_t>(v) * image.width + u) * 3;
          for (int k = 0; k < 3; ++k) sum[k] += image.rgb[i + k];
          ++count;
        }
      }
      const std::size_t o = (static_cast<std::size_t>(y) * out.width + x) * 3;
      for (int k = 0; k < 3; ++k)
        out.rgb[o + k] = static_cast<std::uint8_t>((2 * sum[k] + count) / (2 * count));
    }
  }
  return out;
}

Image tile_images(const std::vector<Image>& tiles, const TileLayout& layout) {
  if (layout.columns < 1) throw std::invalid_argument("tile_images: columns must be >= 1");
  if (layout.border < 0) throw std::invalid_argument("tile_images: border must be >= 0");
  if (tiles.empty()) return {};
  const int w = tiles.front().width, h = tiles.front().height, b = layout.border;
  for (const Image& t : tiles) {
    if (t.width != w || t.height != h)
      throw std::invalid_argument("tile_images: tiles of different sizes");
  }
  const int count = static_cast<int>(tiles.size());
  const int columns = std::min(layout.columns, count), rows = (count + columns - 1) / columns;
  Image sheet{columns * w + (columns + 1) * b, rows * h + (rows + 1) * b, {}};
  sheet.rgb.resize(static_cast<std::size_t>(sheet.width) * sheet.height * 3);
  auto fill = [&](int x0, int y0, int x1, int y1, const std::array<std::uint8_t, 3>& c) {
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const std::size_t i = (static_cast<std::size_t>(y) * sheet.width + x) * 3;
        for (int k = 0; k < 3; ++k) sheet.rgb[i + k] = c[k];
      }
    }
  };
  fill(0, 0, sheet.width, sheet.height, layout.border_color);
  for (int cell = 0; cell < rows * columns; ++cell) {
    const int x0 = b + (cell % columns) * (w + b), y0 = b + (cell / columns) * (h + b);
    if (cell >= count) {
      fill(x0, y0, x0 + w, y0 + h, layout.empty_color);
      continue;
    }
    const Image& t = tiles[cell];
    for (int y = 0; y < h; ++y) {
      std::copy_n(t.rgb.begin() + static_cast<std::ptrdiff_t>(y) * w * 3, w * 3,
                  sheet.rgb.begin() + (static_cast<std::ptrdiff_t>(y0 + y) * sheet.width + x0) * 3);
    }
  }
  return sheet;
}

ImageComparison compare_images(const Image& actual, const Image& expected,
                               const ImageTolerance& tolerance) {
  const int channel_tolerance = tolerance.channel_levels;
  ImageComparison c{
      actual.width == expected.width && actual.height == expected.height, 0, 0, 0.0, {}, false};
  if (!c.same_size) {
    c.differing_pixels = std::max<long>(1, static_cast<long>(actual.width) * actual.height);
    c.differing_fraction = 1.0;
    c.max_channel_difference = 255;
    c.diff = actual;
    return c;
  }
  c.diff = Image{expected.width, expected.height, std::vector<std::uint8_t>(expected.rgb.size())};
  const std::size_t pixels = static_cast<std::size_t>(expected.width) * expected.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(int(actual.rgb[3 * p + k]) - int(expected.rgb[3 * p + k])));
    c.max_channel_difference = std::max(c.max_channel_difference, worst);
    if (worst > channel_tolerance) {
      ++c.differing_pixels;
      c.diff.rgb[3 * p] = 255, c.diff.rgb[3 * p + 1] = 0, c.diff.rgb[3 * p + 2] = 255;
    } else {
      const int grey =
          (int(expected.rgb[3 * p]) + expected.rgb[3 * p + 1] + expected.rgb[3 * p + 2]) / 3;
      const auto faded = static_cast<std::uint8_t>(128 + grey / 2);
      c.diff.rgb[3 * p] = c.diff.rgb[3 * p + 1] = c.diff.rgb[3 * p + 2] = faded;
    }
  }
  c.differing_fraction = pixels == 0 ? 0.0 : static_cast<double>(c.differing_pixels) / pixels;
  c.matches = c.differing_fraction <= tolerance.max_differing_fraction;
  return c;
}

ImageComparison compare_images(const Image& actual, const Image& expected, int channel_tolerance) {
  return compare_images(actual, expected, ImageTolerance{channel_tolerance, 0.0});
}

bool is_diff_highlight(const std::array<std::uint8_t, 3>& pixel) {
  // The dimmed reference is grey with every channel >= 128; magenta has green 0.
  return pixel[0] == 255 && pixel[1] == 0 && pixel[2] == 255;
}

}  // namespace ovoid::render
