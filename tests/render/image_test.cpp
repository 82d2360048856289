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

TEST_CASE("shrink averages each block, edge blocks over the pixels they hold", "[render][image]") {
  // 5 × 3, red channel = x + 10 y, green = 2 x, blue = 255 - y.
  ovoid::render::Image image{5, 3, std::vector<std::uint8_t>(5 * 3 * 3)};
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) {
      const std::size_t i = (std::size_t(y) * 5 + x) * 3;
      image.rgb[i] = static_cast<std::uint8_t>(x + 10 * y);
      image.rgb[i + 1] = static_cast<std::uint8_t>(2 * x);
      image.rgb[i + 2] = static_cast<std::uint8_t>(255 - y);
    }
  }
  const ovoid::render::Image half = ovoid::render::shrink(image, 2);
  REQUIRE(half.width == 3);
  REQUIRE(half.height == 2);
  // Block (0,0): x 0..1, y 0..1 → red (0+1+10+11)/4 = 5.5 → 6, green (0+2+0+2)/4 = 1,
  // blue (255+255+254+254)/4 = 254.5 → 255 (round half up).
  CHECK(half.at(0, 0) == std::array<std::uint8_t, 3>{6, 1, 255});
  // Block (2,0): the column x = 4 only, y 0..1 → red (4+14)/2 = 9, green 8, blue 254.5 → 255.
  CHECK(half.at(2, 0) == std::array<std::uint8_t, 3>{9, 8, 255});
  // Block (2,1): the single pixel (4, 2).
  CHECK(half.at(2, 1) == image.at(4, 2));
  // Block (1,1): x 2..3, y = 2 → red (22+23)/2 = 22.5 → 23, green 5, blue 253.
  CHECK(half.at(1, 1) == std::array<std::uint8_t, 3>{23, 5, 253});
  CHECK(ovoid::render::shrink(image, 1).rgb == image.rgb);
  CHECK_THROWS_AS(ovoid::render::shrink(image, 0), std::invalid_argument);
}

TEST_CASE("tile_images lays tiles out row by row inside a border", "[render][image]") {
  auto flat = [](int w, int h, std::uint8_t v) {
    return ovoid::render::Image{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 3, v)};
  };
  std::vector<ovoid::render::Image> tiles;
  for (int i = 0; i < 5; ++i) tiles.push_back(flat(4, 3, static_cast<std::uint8_t>(10 + i)));
  tiles[1].rgb[0] = 200;  // tile 1's top left pixel, red channel
  ovoid::render::TileLayout layout;
  layout.columns = 3;
  layout.border = 1;
  layout.border_color = {7, 8, 9};
  layout.empty_color = {250, 251, 252};
  const ovoid::render::Image sheet = ovoid::render::tile_images(tiles, layout);
  REQUIRE(sheet.width == 3 * 4 + 4 * 1);
  REQUIRE(sheet.height == 2 * 3 + 3 * 1);
  using Px = std::array<std::uint8_t, 3>;
  CHECK(sheet.at(0, 0) == Px{7, 8, 9});         // outer border
  CHECK(sheet.at(1, 1) == Px{10, 10, 10});      // tile 0 at (1, 1)
  CHECK(sheet.at(4, 3) == Px{10, 10, 10});      // tile 0's bottom right
  CHECK(sheet.at(5, 1) == Px{7, 8, 9});         // border between tiles 0 and 1
  CHECK(sheet.at(6, 1) == Px{200, 11, 11});     // tile 1's top left pixel
  CHECK(sheet.at(11, 1) == Px{12, 12, 12});     // tile 2 starts at x = 1 + 2·5
  CHECK(sheet.at(1, 4) == Px{7, 8, 9});         // border between the rows
  CHECK(sheet.at(1, 5) == Px{13, 13, 13});      // tile 3: row 1, column 0
  CHECK(sheet.at(6, 7) == Px{14, 14, 14});      // tile 4: row 1, column 1
  CHECK(sheet.at(11, 5) == Px{250, 251, 252});  // the empty last cell
  CHECK(sheet.at(sheet.width - 1, sheet.height - 1) == Px{7, 8, 9});
  // Fewer tiles than columns: the grid narrows to them.
  layout.columns = 6;
  const ovoid::render::Image row = ovoid::render::tile_images({tiles[0], tiles[1]}, layout);
  CHECK(row.width == 2 * 4 + 3);
  CHECK(row.height == 3 + 2);
  CHECK(ovoid::render::tile_images({}, layout).width == 0);
  CHECK_THROWS_AS(ovoid::render::tile_images({tiles[0], flat(3, 3, 0)}, layout),
                  std::invalid_argument);
}
