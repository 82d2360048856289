// Words on images (render/text.h): pinned to the font file by a golden image, drawn only inside
// the box they measure, deterministic; legend words and anchored labels land where the scene says;
// a scene without words is untouched by them (the older goldens keep passing byte for byte).
// Tests that draw text skip (exit 77) when the font file is absent.
#include "render/text.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <iostream>

#include "core/error.h"
#include "golden.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "tests/support/shared_data.h"  // kSkipExitCode

namespace {

using ovoid::render::Image;

void require_font() {
  if (!ovoid::render::font_available()) {
    std::cout << "SKIP: the font file '" << ovoid::render::font_path()
              << "' is absent (Debian: fonts-dejavu-core; or set $OVOID_FONT)\n";
    std::cout.flush();
    std::exit(ovoid::test::kSkipExitCode);
  }
}

Image white(int width, int height) {
  return Image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 3, 255)};
}

bool is_white(const Image& image, int x, int y) {
  return image.at(x, y) == std::array<std::uint8_t, 3>{255, 255, 255};
}

}  // namespace

TEST_CASE("a label is the golden image of DejaVu Sans, drawn inside its measured box",
          "[render][text][golden]") {
  require_font();
  Image image = white(260, 44);
  ovoid::render::LabelStyle style;
  style.pixel_height = 14;
  style.backdrop_alpha = 0;
  const std::string text = "frame 12 · 0.400 s  Head – LeftHand";
  const ovoid::render::TextBox box = ovoid::render::draw_label(image, 6, 6, text, style);
  ovoid::test::check_golden(image, "text-label");
  // Every inked pixel is inside the box (glyph overhangs of a pixel or two allowed at the ends).
  long inked = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (is_white(image, x, y)) continue;
      ++inked;
      CAPTURE(x, y);
      CHECK(x >= box.x - 1);
      CHECK(x <= box.x + box.width + 1);
      CHECK(y >= box.y);
      CHECK(y < box.y + box.height);
    }
  }
  CHECK(inked > 200);
  // The same text drawn again: the same bytes.
  Image again = white(260, 44);
  ovoid::render::draw_label(again, 6, 6, text, style);
  CHECK(again.rgb == image.rgb);
}

TEST_CASE("a font file that is missing or not a font is an error naming it", "[render][text]") {
  CHECK_THROWS_WITH(
      ovoid::render::Font("/nonexistent/font.ttf"),
      Catch::Contains("/nonexistent/font.ttf") && Catch::Contains("fonts-dejavu-core"));
  CHECK_THROWS_WITH(ovoid::render::Font(std::string(OVOID_SOURCE_DIR) + "/CMakeLists.txt"),
                    Catch::Contains("not a TrueType font"));
}

TEST_CASE("legend words go right of their swatches and leave the swatches as they were",
          "[render][text]") {
  require_font();
  ovoid::render::Renderer renderer;
  ovoid::render::Scene scene;
  scene.legend = {{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
  const Image plain = renderer.render(scene, 320, 240);
  scene.legend_labels = {"colliding", "free"};
  const Image worded = renderer.render(scene, 320, 240);
  // Swatch side 240/16 = 15 px, gap 5 px: swatches in columns 5..19, words from column 35 on.
  long changed = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      if (plain.at(x, y) == worded.at(x, y)) continue;
      ++changed;
      CAPTURE(x, y);
      CHECK(x >= 20);
      CHECK(y < 45);
    }
  }
  CHECK(changed > 50);
}

TEST_CASE("an anchored label sits just right of and above its point's projection",
          "[render][text]") {
  require_font();
  ovoid::render::Renderer renderer;
  ovoid::render::Scene scene;
  scene.camera = ovoid::render::Camera{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 30.0};
  // The point (1, 0.5, 0) projects to x = 160 + 160 f / a, y = 120 - 120 f / 2 with f = 1 / (10
  // tan 15°) the NDC per unit at depth 10, a = 4/3.
  const double f = 1.0 / (10 * std::tan(15.0 * 3.14159265358979 / 180));
  const double px = 160 + 160 * f / (320.0 / 240.0), py = 120 - 120 * f * 0.5;
  scene.labels.push_back({"Head – Hand", Eigen::Vector3d(1, 0.5, 0), {0, 0}, {0, 0, 0}});
  const Image image = renderer.render(scene, 320, 240);
  int x0 = 320, x1 = -1, y0 = 240, y1 = -1;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      if (is_white(image, x, y)) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  CAPTURE(px, py, x0, x1, y0, y1);
  REQUIRE(x1 >= 0);
  CHECK(x0 >= px);
  CHECK(x0 <= px + 8);  // the offset (a third of the text height) and the backdrop's padding
  CHECK(y1 <= py);
  CHECK(y1 >= py - 8);
}
