// Golden-image comparison for the render tests.
//
// check_golden(image, name) compares with tests/golden/NAME.png: a pixel differs when one of its
// channels is more than kGoldenChannelTolerance levels away, and the test fails when more than
// kGoldenMaxDifferingFraction of the pixels differ (render::ImageTolerance, the rule `ovoid render
// --compare` applies too). On failure the rendered image and the diff
// (differing pixels magenta) are written under the build tree and their paths printed.
// Regenerate the goldens (after a deliberate change, on llvmpipe):
//   OVOID_UPDATE_GOLDEN=1 build/tests/render_tests '[golden]'
#pragma once

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image.h"

namespace ovoid::test {

/// The rule of render::ImageTolerance's defaults, the same as `ovoid render --compare`'s.
inline constexpr int kGoldenChannelTolerance = render::ImageTolerance{}.channel_levels;
inline constexpr double kGoldenMaxDifferingFraction =
    render::ImageTolerance{}.max_differing_fraction;

inline void check_golden(const render::Image& image, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path golden = fs::path(OVOID_SOURCE_DIR) / "tests" / "golden" / (name + ".png");
  const char* update = std::getenv("OVOID_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    render::write_png(golden.string(), image);
    WARN("golden image rewritten: " << golden.string());
    return;
  }
  INFO("golden image " << golden.string());
  REQUIRE(fs::exists(golden));
  const render::Image expected = render::read_png(golden.string());
  const render::ImageComparison c =
      render::compare_images(image, expected, render::ImageTolerance{});
  if (!c.matches) {
    const fs::path dir = fs::path(OVOID_TEST_TMP) / "render";
    fs::create_directories(dir);
    const fs::path actual = dir / (name + "-actual.png"), diff = dir / (name + "-diff.png");
    render::write_png(actual.string(), image);
    render::write_png(diff.string(), c.diff);
    FAIL_CHECK("image differs from " << golden.string() << ": " << c.differing_pixels << " pixels ("
                                     << 100 * c.differing_fraction << " %), max channel difference "
                                     << c.max_channel_difference << "; rendered: "
                                     << actual.string() << "; diff: " << diff.string());
  }
}

}  // namespace ovoid::test
