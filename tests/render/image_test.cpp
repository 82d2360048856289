// PNG round trip and the tolerant image comparison the golden tests rely on.
#include "render/image.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "core/error.h"

namespace {

ovoid::render::Image gradient(int w, int h) {
  ovoid::render::Image image{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 3)};
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
    image.rgb[i] = static_cast<std::uint8_t>((i * 7) % 256);
  return image;
}

}  // namespace

TEST_CASE("PNG encoding round-trips exactly and is deterministic", "[render][image]") {
  const ovoid::render::Image image = gradient(37, 23);
  const std::filesystem::path dir = std::filesystem::path(OVOID_TEST_TMP) / "render";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "roundtrip.png").string();
  ovoid::render::write_png(path, image);
  const ovoid::render::Image back = ovoid::render::read_png(path);
  CHECK(back.width == 37);
  CHECK(back.height == 23);
  CHECK(back.rgb == image.rgb);
  CHECK(ovoid::render::encode_png(image) == ovoid::render::encode_png(back));
  CHECK_THROWS_AS(ovoid::render::read_png((dir / "missing.png").string()), ovoid::InputError);
  CHECK_THROWS_AS(ovoid::render::write_png((dir / "no-such-dir" / "x.png").string(), image),
                  ovoid::InputError);
}

TEST_CASE("image comparison counts pixels beyond the channel tolerance", "[render][image]") {
  const ovoid::render::Image a = gradient(10, 10);
  ovoid::render::Image b = a;
  b.rgb[0] = static_cast<std::uint8_t>(b.rgb[0] + 3);       // within tolerance 3
  b.rgb[30] = static_cast<std::uint8_t>(b.rgb[30] ^ 0x80);  // pixel 10: far off
  b.rgb[61] = static_cast<std::uint8_t>(b.rgb[61] + 4);     // pixel 20: just beyond
  const ovoid::render::ImageComparison c = ovoid::render::compare_images(b, a, 3);
  CHECK(c.same_size);
  CHECK(c.differing_pixels == 2);
  CHECK(c.differing_fraction == Approx(0.02));
  CHECK(c.max_channel_difference == 128);
  CHECK(c.diff.at(0, 1) == std::array<std::uint8_t, 3>{255, 0, 255});
  CHECK(c.diff.at(1, 0) != std::array<std::uint8_t, 3>{255, 0, 255});
  const ovoid::render::ImageComparison other = ovoid::render::compare_images(gradient(10, 9), a, 3);
  CHECK_FALSE(other.same_size);
  CHECK(other.differing_fraction == 1.0);
}
