// The review page of `ovoid check --html DIR` and `ovoid demo` (view/report_page.h), read back as
// files: one table row per reported pair, in the JSON's order; every picture named by the page
// exists and decodes at the size the page states; the timeline's bars sit at the frames' times.
// The same page in a real browser: tests/browser/report_page_test.py.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "core/text.h"
#include "render/image.h"
#include "tests/support/cli_run.h"
#include "view/report_page.h"

namespace {

namespace fs = std::filesystem;

constexpr ovoid::test::CliDir kPage{"report-page"}, kDemo{"report-page-demo"};

const std::string kArmSwing = std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_arm_swing.json";

std::vector<std::smatch> matches(const std::string& text, const std::regex& pattern) {
  std::vector<std::smatch> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
       it != std::sregex_iterator(); ++it)
    out.push_back(*it);
  return out;
}

}  // namespace

TEST_CASE("check --html writes a page whose rows are the JSON's pairs and whose pictures decode",
          "[cli][check][html]") {
  const fs::path dir = kPage.fresh("page"), json = kPage.path() / "report.json";
  const ovoid::test::Run r =
      kPage.run("check '" + kArmSwing + "' --html " + dir.string() + " --json " + json.string());
  REQUIRE(r.exit_code == 1);  // the arm swing collides
  CHECK(r.err.find("report page " + (dir / "index.html").string()) != std::string::npos);
  const nlohmann::json doc = nlohmann::json::parse(ovoid::test::slurp(json));
  const std::string page = ovoid::test::slurp(dir / "index.html");
  std::vector<std::string> expected, got;
  for (const char* list : {"collisions", "contacts"}) {
    for (const nlohmann::json& p : doc[list]) {
      expected.push_back(std::string(list) == "collisions" ? "collision" : "contact");
      expected.back() += " " + p["a"].get<std::string>() + " " + p["b"].get<std::string>();
    }
  }
  for (const std::smatch& m : matches(
           page, std::regex("<tr class=\"pair (\\w+)\" data-a=\"([^\"]*)\" data-b=\"([^\"]*)\"")))
    got.push_back(m[1].str() + " " + m[2].str() + " " + m[3].str());
  CHECK(got == expected);
  // Every picture: a PNG of the stated size; one per pair (fewer than the cap of 24).
  const auto images =
      matches(page, std::regex("<img src=\"([^\"]+)\" width=\"(\\d+)\" height=\"(\\d+)\""));
  CHECK(images.size() == expected.size());
  for (const std::smatch& m : images) {
    const ovoid::render::Image image = ovoid::render::read_png((dir / m[1].str()).string());
    CHECK(image.width == std::stoi(m[2].str()));
    CHECK(image.height == std::stoi(m[3].str()));
  }
  // Self-contained: no script, nothing fetched from the network.
  CHECK(page.find("<script") == std::string::npos);
  CHECK(page.find("http://") == page.find("http://www.w3.org/2000/svg"));
  CHECK(page.find("https://") == std::string::npos);
  CHECK(nlohmann::json::parse(ovoid::test::slurp(dir / "report-1.json")) == doc);
}

TEST_CASE("a timeline's bars span their frames' times and its thin bars the continuous times",
          "[cli][html]") {
  // 2 s clip at 10 fps from t = 0: frames 5..9 span [0.5, 1.0) s, x = 120..240 of 480 px.
  const nlohmann::json pair = {{"intervals", {{5, 9}}}, {"times", {{1.5, 1.75}}}};
  const std::string svg = ovoid::view::timeline_svg(pair, 0.0, 2.0, 10.0, "red", 480);
  CHECK(svg.find("class=\"sampled\" x=\"120.00\" y=\"0\" width=\"120.00\"") != std::string::npos);
  CHECK(svg.find("class=\"continuous\" x=\"360.00\" y=\"15\" width=\"60.00\"") !=
        std::string::npos);
  CHECK(ovoid::escape_markup("a<b & \"c\"") == "a&lt;b &amp; &quot;c&quot;");
}

TEST_CASE("demo writes a report page for its clips and prints its path", "[cli][demo][html]") {
  const fs::path out = kDemo.fresh("demo");
  const ovoid::test::Run r = kDemo.run("demo --out " + out.string());
  REQUIRE(r.exit_code == 0);
  const fs::path index = out / "report" / "index.html";
  CHECK(r.err.find("report page " + index.string()) != std::string::npos);
  const std::string page = ovoid::test::slurp(index);
  CHECK(matches(page, std::regex("<section class=\"report\"")).size() == 3);
}
