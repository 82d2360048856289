#include "render/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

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

ImageComparison compare_images(const Image& actual, const Image& expected, int channel_tolerance) {
  ImageComparison c{
      actual.width == expected.width && actual.height == expected.height, 0, 0, 0.0, {}};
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
  return c;
}

}  // namespace ovoid::render
