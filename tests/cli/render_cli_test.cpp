// `ovoid render` and `ovoid figures` as a user runs them: one image per pair drawn in the colour
// of the relation `ovoid classify` reports, the figures named after their figures, and bad input
// rejected with exit code 2 before anything is written.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/pairs_csv.h"
#include "render/image.h"
#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"render-cli"};

// Separated, touching (unit spheres at distance 2), overlapping.
const std::string kPairs = ovoid::cli::pairs_csv_header() +
                           "\n"
                           "0,0,0,1,0,0,0,1,1,1, 5,0,0,1,0,0,0,1,2,3\n"
                           "0,0,0,1,0,0,0,1,1,1, 2,0,0,2,0,0,0,1,1,1\n"
                           "0,0,0,1,0,0,0,1,1,1, 1.5,0,0,0.3,0.4,0,0.1,1,0.5,0.5\n";

fs::path write_pairs(const std::string& text) {
  return kCli.write("pairs.csv", text);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

double fraction(const ovoid::render::Image& image,
                bool (*test)(const std::array<std::uint8_t, 3>&)) {
  long n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) n += test(image.at(x, y)) ? 1 : 0;
  }
  return double(n) / (double(image.width) * image.height);
}

bool reddish(const std::array<std::uint8_t, 3>& p) {
  // Red, not amber: green and blue stay together (shading and white highlights keep them equal).
  return p[0] > p[1] + 60 && p[0] > p[2] + 60 && std::abs(int(p[1]) - int(p[2])) < 30;
}
bool amber(const std::array<std::uint8_t, 3>& p) {
  return p[0] > p[2] + 60 && p[1] > p[2] + 40;
}
bool bluish(const std::array<std::uint8_t, 3>& p) {
  return p[2] > p[0] + 30 && p[2] > p[1];
}

}  // namespace

TEST_CASE("render draws each pair in the colour of its certified relation", "[cli][render]") {
  const fs::path csv = write_pairs(kPairs), out = kCli.fresh("pairs"),
                 json = kCli.path() / "render.json";
  const Run classify = kCli.run("classify " + csv.string());
  REQUIRE(classify.exit_code == 0);
  const Run r = kCli.run("render " + csv.string() + " --out " + out.string() +
                         " --size 160x120 --json " + json.string());
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> words = lines_of(classify.out), lines = lines_of(r.out);
  REQUIRE(words == std::vector<std::string>{"separated", "touching", "overlapping"});
  REQUIRE(lines.size() == words.size());
  const nlohmann::json doc = nlohmann::json::parse(slurp(json));
  CHECK(doc["version"] == 1);
  REQUIRE(doc["images"].size() == 3);
  for (std::size_t i = 0; i < words.size(); ++i) {
    CAPTURE(i, lines[i]);
    const std::string file = (out / ("pair-00" + std::to_string(i + 1) + ".png")).string();
    CHECK(lines[i] == file + " " + words[i]);
    CHECK(doc["images"][i]["relation"] == words[i]);
    const ovoid::render::Image image = ovoid::render::read_png(file);
    CHECK(image.width == 160);
    CHECK(image.height == 120);
    // Drawn as colliding (red) exactly when classify reports overlap; touching is amber.
    CHECK((fraction(image, reddish) > 0.02) == (words[i] == "overlapping"));
    CHECK((fraction(image, amber) > 0.02) == (words[i] == "touching"));
    CHECK((fraction(image, bluish) > 0.02) == (words[i] == "separated"));
  }
}

TEST_CASE("render gives the same image through either context provider", "[cli][render]") {
  const fs::path csv = write_pairs(kPairs);
  const fs::path a = kCli.fresh("osmesa"), b = kCli.fresh("egl");
  REQUIRE(kCli.run("render " + csv.string() + " --out " + a.string() +
                   " --size 160x120 --context osmesa")
              .exit_code == 0);
  REQUIRE(
      kCli.run("render " + csv.string() + " --out " + b.string() + " --size 160x120 --context egl")
          .exit_code == 0);
  for (const char* name : {"pair-001.png", "pair-002.png", "pair-003.png"}) {
    CAPTURE(name);
    const ovoid::render::ImageComparison c = ovoid::render::compare_images(
        ovoid::render::read_png((b / name).string()), ovoid::render::read_png((a / name).string()),
        ovoid::render::ImageTolerance{});
    CHECK(c.matches);
  }
}

TEST_CASE("render and figures reject bad options and input with exit code 2", "[cli][render]") {
  const fs::path csv = write_pairs(kPairs), out = kCli.fresh("bad");
  struct Case {
    std::string arguments;
    const char* message;
  };
  const Case cases[] = {
      {"render " + csv.string(), "missing --out"},
      {"render " + csv.string() + " --out " + out.string() + " --size 160", "option '--size'"},
      {"render " + csv.string() + " --out " + out.string() + " --size 0x10", "option '--size'"},
      {"render " + csv.string() + " --out " + out.string() + " --camera fisheye",
       "unknown preset 'fisheye'"},
      {"render " + csv.string() + " --out " + out.string() + " --context glx",
       "unknown provider 'glx'"},
      {"render " + csv.string() + " --out " + out.string() + " --frame 3",
       "option '--frame': only for a clip or scene"},
      {"render clip.bvh --out " + out.string(), "one of --frame N, --all, --frames A:B"},
      {"figures --out " + out.string() + " --only fig99", "unknown figure 'fig99'"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.arguments);
    const Run r = kCli.run(c.arguments);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(c.message) != std::string::npos);
  }
  // A bad row: the error names the line and field, and nothing is drawn.
  const fs::path bad = write_pairs(kPairs + "0,0,0,1,0,0,0,1,0,1,5,0,0,1,0,0,0,1,2,3\n");
  const Run r = kCli.run("render " + bad.string() + " --out " + out.string());
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find(":5: field 'arb'") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("figures are written under their figures' names", "[cli][render]") {
  const fs::path out = kCli.fresh("figures");
  const Run r = kCli.run("figures --out " + out.string() +
                         " --only fig24,fig25,fig26,contact --size 160x120");
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> lines = lines_of(r.out);
  REQUIRE(lines.size() == 4);
  for (const char* name :
       {"fig24-ellipsoids.png", "fig25-polyhedra.png", "fig26-spheres.png", "contact-pair.png"}) {
    CAPTURE(name);
    const ovoid::render::Image image = ovoid::render::read_png((out / name).string());
    CHECK(image.width == 160);
    CHECK(image.height == 120);
    // Not blank: the figure draws something over the white background.
    CHECK(fraction(image, [](const std::array<std::uint8_t, 3>& p) {
            return p[0] < 240 || p[2] < 240;
          }) > 0.02);
  }
  CHECK(r.err.find("contact: left separated") != std::string::npos);
  // Figure 24 shows both free (blue) and colliding (red) ellipsoids.
  const ovoid::render::Image field =
      ovoid::render::read_png((out / "fig24-ellipsoids.png").string());
  CHECK(fraction(field, reddish) > 0.01);
  CHECK(fraction(field, bluish) > 0.01);
  // --only draws just the named figures.
  const fs::path some = kCli.fresh("some-figures");
  REQUIRE(kCli.run("figures --out " + some.string() + " --only fig26 --size 160x120").exit_code ==
          0);
  CHECK(fs::exists(some / "fig26-spheres.png"));
  CHECK_FALSE(fs::exists(some / "fig24-ellipsoids.png"));
}
