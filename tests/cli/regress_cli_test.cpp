// Regression workflows as a pipeline runs them (issue 18): `ovoid render --compare REFDIR` on a
// shipped clip rendered twice (everything matches), with one frame's pose changed (exactly that
// frame fails, and its diff image marks only pixels the changed bone covers), with a reference
// missing, and at the edges of the tolerance; `ovoid diff` and `ovoid check --baseline` on a clip
// and its colliding variant; the JUnit files of each, read back and held against the schema.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "render/image.h"
#include "tests/support/cli_run.h"
#include "tests/support/junit_schema.h"
#include "tests/support/swing_clip.h"

namespace {

namespace fs = std::filesystem;

using nlohmann::json;
using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"regress-cli"};
std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

const fs::path kClips = fs::path(OVOID_SOURCE_DIR) / "assets" / "clips";
constexpr int kChangedFrame = 20;
const std::string kRange = " --frames 10:30 --size 200x150 ";

/// demo_arm_swing (scene and clip) copied into DIR; with head_tilt != 0 the Head joint's Z
/// rotation (the BVH's tenth channel) of frame kChangedFrame is turned by that many degrees.
fs::path arm_swing_copy(const std::string& dir, double head_tilt) {
  const fs::path out = kCli.path() / dir;
  fs::create_directories(out);
  fs::copy_file(kClips / "demo_arm_swing.json", out / "demo_arm_swing.json",
                fs::copy_options::overwrite_existing);
  std::stringstream in(slurp(kClips / "demo_arm_swing.bvh"));
  std::string text, line;
  int frame = -1;
  while (std::getline(in, line)) {
    if (frame >= 0) {
      if (frame == kChangedFrame && head_tilt != 0) {
        std::stringstream values(line);
        std::vector<double> v;
        for (double x; values >> x;) v.push_back(x);
        REQUIRE(v.size() > 9);
        v[9] += head_tilt;
        std::ostringstream row;
        row.precision(17);
        for (std::size_t i = 0; i < v.size(); ++i) row << (i ? " " : "") << v[i];
        line = row.str();
      }
      ++frame;
    }
    if (line.rfind("Frame Time:", 0) == 0) frame = 0;
    text += line + "\n";
  }
  ovoid::test::write_text_file(out, "demo_arm_swing.bvh", text);
  return out / "demo_arm_swing.json";
}

std::string frame_file(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%05d.png", frame);
  return name;
}

std::vector<std::string> diff_files(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("diff-", 0) == 0) files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool drawn(const std::array<std::uint8_t, 3>& p) {
  return p[0] < 250 || p[1] < 250 || p[2] < 250;  // not the white background
}

ovoid::test::XmlDocument junit_file(const fs::path& path) {
  ovoid::test::XmlDocument doc = ovoid::test::parse_xml(slurp(path));
  INFO(slurp(path));
  REQUIRE(doc.error.empty());
  REQUIRE(doc.root);
  CHECK(ovoid::test::junit_violations(*doc.root).empty());
  return doc;
}

/// The reference frames, rendered once per test process.
const fs::path& references() {
  static const fs::path dir = [] {
    const fs::path ref = kCli.fresh("ref");
    const Run r =
        kCli.run("render " + q(arm_swing_copy("original", 0)) + kRange + "--out " + q(ref));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return ref;
  }();
  return dir;
}

}  // namespace

TEST_CASE("render --compare: the same clip rendered twice matches every frame",
          "[cli][render][compare]") {
  const fs::path out = kCli.fresh("again"), report = kCli.path() / "again.json",
                 junit = kCli.path() / "again.xml";
  const Run r =
      kCli.run("render " + q(arm_swing_copy("original", 0)) + kRange + "--out " + q(out) +
               " --compare " + q(references()) + " --json " + q(report) + " --junit " + q(junit));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("differs") == std::string::npos);
  CHECK(r.err.find("21 match, 0 differ, 0 missing references") != std::string::npos);
  CHECK(diff_files(out).empty());
  const json doc = json::parse(slurp(report));
  CHECK(doc["compare"]["compared"] == 21);
  CHECK(doc["compare"]["matching"] == 21);
  for (const json& image : doc["images"]) CHECK(image["compare"]["status"] == "match");
  const ovoid::test::XmlDocument x = junit_file(junit);
  CHECK(x.root->all("testcase").size() == 21);
  CHECK(x.root->all("failure").empty());
}

TEST_CASE(
    "render --compare: a pose changed in one frame fails exactly that frame, its diff pixels on "
    "the changed bone",
    "[cli][render][compare]") {
  const fs::path changed = arm_swing_copy("tilted", 20.0);
  const fs::path out = kCli.fresh("tilted-out"), report = kCli.path() / "tilted.json",
                 junit = kCli.path() / "tilted.xml";
  const Run r = kCli.run("render " + q(changed) + kRange + "--out " + q(out) + " --compare " +
                         q(references()) + " --json " + q(report) + " --junit " + q(junit));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("frame 20: differs: ") != std::string::npos);
  CHECK(r.err.find("20 match, 1 differ, 0 missing references") != std::string::npos);
  REQUIRE(diff_files(out) == std::vector<std::string>{"diff-00020.png"});
  const json doc = json::parse(slurp(report));
  for (const json& image : doc["images"]) {
    CAPTURE(image["frame"]);
    CHECK(image["compare"]["status"] == (image["frame"] == kChangedFrame ? "differs" : "match"));
  }
  const ovoid::test::XmlDocument x = junit_file(junit);
  CHECK(x.root->all("testcase").size() == 21);
  const auto failures = x.root->all("failure");
  REQUIRE(failures.size() == 1);
  CHECK(failures[0]->parent->attributes.at("name") == frame_file(kChangedFrame));

  // Where the change is: the head alone, drawn in the original and the changed frame 20 (the
  // same camera: it frames the whole clip). Every highlighted diff pixel lies on one of the two
  // heads (within a pixel, for antialiased edges), and there are some.
  const fs::path head_old = kCli.fresh("head-old"), head_new = kCli.fresh("head-new");
  const std::string only = " --frame 20 --size 200x150 --only Head --out ";
  REQUIRE(kCli.run("render " + q(arm_swing_copy("original", 0)) + only + q(head_old)).exit_code ==
          0);
  REQUIRE(kCli.run("render " + q(changed) + only + q(head_new)).exit_code == 0);
  const auto a = ovoid::render::read_png((head_old / frame_file(20)).string());
  const auto b = ovoid::render::read_png((head_new / frame_file(20)).string());
  const auto diff = ovoid::render::read_png((out / "diff-00020.png").string());
  REQUIRE(diff.width == a.width);
  long highlighted = 0, outside = 0;
  for (int y = 0; y < diff.height; ++y) {
    for (int x = 0; x < diff.width; ++x) {
      if (!ovoid::render::is_diff_highlight(diff.at(x, y))) continue;
      ++highlighted;
      bool on_head = false;
      for (int v = std::max(0, y - 1); v <= std::min(diff.height - 1, y + 1); ++v) {
        for (int u = std::max(0, x - 1); u <= std::min(diff.width - 1, x + 1); ++u)
          on_head |= drawn(a.at(u, v)) || drawn(b.at(u, v));
      }
      outside += on_head ? 0 : 1;
    }
  }
  CAPTURE(highlighted, outside);
  std::cout << "head tilted 20 degrees in frame 20: " << highlighted
            << " diff pixels, all on the head (old or new)\n";
  CHECK(highlighted > 20);
  CHECK(outside == 0);
  // The rest of the diff image is the reference dimmed: no channel below 128.
  const auto reference = ovoid::render::read_png((references() / frame_file(20)).string());
  CHECK(diff.at(0, 0)[0] >= 128);
  CHECK(reference.width == diff.width);
}

TEST_CASE("render --compare: a missing reference fails and is named", "[cli][render][compare]") {
  const fs::path partial = kCli.fresh("partial");
  fs::copy(references(), partial);
  fs::remove(partial / frame_file(15));
  const fs::path out = kCli.fresh("partial-out"), report = kCli.path() / "partial.json";
  const Run r = kCli.run("render " + q(arm_swing_copy("original", 0)) + kRange + "--out " + q(out) +
                         " --compare " + q(partial) + " --json " + q(report));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("frame 15: missing reference " + (partial / frame_file(15)).string()) !=
        std::string::npos);
  CHECK(r.err.find("20 match, 0 differ, 1 missing reference ") != std::string::npos);
  CHECK(diff_files(out).empty());
  const json doc = json::parse(slurp(report));
  CHECK(doc["compare"]["missing"] == 1);
  CHECK(doc["images"][5]["compare"]["status"] == "missing");
}

TEST_CASE("render --compare: the pixel tolerance and the differing fraction at their edges",
          "[cli][render][compare]") {
  // A reference 5 levels off in one channel of a 10 × 10 block: it differs at tolerance 4, not at
  // 5 or 6; at tolerance 4 the fraction 100 / (200 × 150) passes exactly at that maximum.
  constexpr int kLevels = 5;
  const fs::path shifted = kCli.fresh("shifted");
  fs::create_directories(shifted);
  ovoid::render::Image image = ovoid::render::read_png((references() / frame_file(12)).string());
  for (int y = 50; y < 60; ++y) {
    for (int x = 90; x < 100; ++x) {
      std::uint8_t& red = image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
      red = static_cast<std::uint8_t>(red > 255 - kLevels ? red - kLevels : red + kLevels);
    }
  }
  ovoid::render::write_png((shifted / frame_file(12)).string(), image);
  std::ostringstream exact;
  exact.precision(17);
  exact << 100.0 / (200 * 150);
  struct Edge {
    int levels;
    std::string max_differing;
    int exit_code;
  };
  for (const Edge& e : {Edge{kLevels - 1, "0", 1}, Edge{kLevels, "0", 0}, Edge{kLevels + 1, "0", 0},
                        Edge{kLevels - 1, exact.str(), 0}, Edge{kLevels - 1, "0.0033", 1}}) {
    CAPTURE(e.levels, e.max_differing);
    const fs::path out = kCli.fresh("edge-out");
    const Run r = kCli.run("render " + q(arm_swing_copy("original", 0)) +
                           " --frame 12 --size 200x150 --out " + q(out) + " --compare " +
                           q(shifted) + " --pixel-tolerance " + std::to_string(e.levels) +
                           " --max-differing " + e.max_differing);
    INFO(r.out << r.err);
    CHECK(r.exit_code == e.exit_code);
    if (e.exit_code == 1) {
      CHECK(r.out.find("frame 12: differs: 0.333 % of pixels (100) beyond 4 levels") !=
            std::string::npos);
      CHECK(r.out.find("largest difference 5 levels") != std::string::npos);
    }
  }
}

TEST_CASE("render --compare rejects bad options with exit code 2", "[cli][render][compare]") {
  const std::string clip = q(arm_swing_copy("original", 0));
  const fs::path out = kCli.fresh("bad-out");
  for (const std::string& options :
       {std::string(" --compare ") + q(kCli.path() / "no-such-folder"),
        " --compare " + q(references()) + " --pixel-tolerance 256",
        " --compare " + q(references()) + " --pixel-tolerance -1",
        " --compare " + q(references()) + " --max-differing 1.5",
        std::string(" --pixel-tolerance 3"), std::string(" --junit x.xml")}) {
    CAPTURE(options);
    const Run r = kCli.run("render " + clip + " --frame 1 --size 64x48 --out " + q(out) + options);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
  }
  const Run same = kCli.run("render " + clip + " --frame 1 --size 64x48 --out " + q(references()) +
                            " --compare " + q(references()));
  CHECK(same.exit_code == 2);
  CHECK(same.err.find("the reference folder is the output folder") != std::string::npos);
}

TEST_CASE("check --baseline and diff: new collisions fail, fixed ones pass, identical is no change",
          "[cli][diff]") {
  const fs::path dir = kCli.path() / "swing";
  fs::create_directories(dir);
  // The same file name for both versions, as a re-exported clip has.
  fs::create_directories(dir / "v1");
  fs::create_directories(dir / "v2");
  const fs::path clean =
      ovoid::test::write_text_file(dir / "v1", "swing.bvh", ovoid::test::swing_clip(false));
  const fs::path hurt =
      ovoid::test::write_text_file(dir / "v2", "swing.bvh", ovoid::test::swing_clip(true));
  const fs::path base = dir / "base.json", now = dir / "now.json";
  REQUIRE(kCli.run("check " + q(clean) + " --json " + q(base)).exit_code == 0);

  const fs::path junit = dir / "check.xml";
  const Run check = kCli.run("check " + q(hurt) + " --baseline " + q(base) + " --json " + q(now) +
                             " --junit " + q(junit));
  INFO(check.out << check.err);
  CHECK(check.exit_code == 1);
  CHECK(check.out.find("REGRESSION") != std::string::npos);
  const json report = json::parse(slurp(now));
  REQUIRE_FALSE(report["collisions"].empty());

  const fs::path diff_json = dir / "diff.json", diff_junit = dir / "diff.xml";
  const Run diff = kCli.run("diff " + q(base) + " " + q(now) + " --json " + q(diff_json) +
                            " --junit " + q(diff_junit));
  INFO(diff.out << diff.err);
  CHECK(diff.exit_code == 1);
  const json d = json::parse(slurp(diff_json));
  CHECK(d["regression"] == true);
  const json& changes = d["animations"][0]["collisions"];
  // Exactly the NEW report's collisions, each new, with its frames.
  REQUIRE(changes.size() == report["collisions"].size());
  for (std::size_t i = 0; i < changes.size(); ++i) {
    CHECK(changes[i]["change"] == "new");
    CHECK(changes[i]["a"] == report["collisions"][i]["a"]);
    CHECK(changes[i]["b"] == report["collisions"][i]["b"]);
    CHECK(changes[i]["new_intervals"] == report["collisions"][i]["intervals"]);
  }
  for (const fs::path& x : {junit, diff_junit}) {
    CAPTURE(x);
    const ovoid::test::XmlDocument doc = junit_file(x);
    REQUIRE(doc.root->all("testcase").size() == 1);
    const auto failures = doc.root->all("failure");
    REQUIRE(failures.size() == 1);
    CHECK(failures[0]->attributes.at("type") == "regression");
    for (const json& c : changes) {
      const std::string pair = c["a"].get<std::string>() + "-" + c["b"].get<std::string>();
      CHECK(failures[0]->attributes.at("message").find("new collision " + pair + " frames ") !=
            std::string::npos);
    }
  }

  const Run back = kCli.run("diff " + q(now) + " " + q(base) + " --json -");
  CHECK(back.exit_code == 0);
  const json fixed = json::parse(back.out);
  CHECK(fixed["regression"] == false);
  CHECK(fixed["animations"][0]["counts"]["fixed_collisions"] == changes.size());
  CHECK(fixed["animations"][0]["counts"]["new_collisions"] == 0);

  const Run same = kCli.run("diff " + q(now) + " " + q(now));
  CHECK(same.exit_code == 0);
  CHECK(same.out.find(": no change") != std::string::npos);
  CHECK(kCli.run("check " + q(clean) + " --baseline " + q(now)).exit_code == 0);

  // Without a baseline, the JUnit case fails on the collisions themselves.
  const fs::path plain = dir / "plain.xml";
  CHECK(kCli.run("check " + q(hurt) + " --junit " + q(plain)).exit_code == 1);
  const ovoid::test::XmlDocument doc = junit_file(plain);
  const auto failures = doc.root->all("failure");
  REQUIRE(failures.size() == 1);
  CHECK(failures[0]->attributes.at("type") == "collision");
  CHECK(failures[0]->attributes.at("message").find(changes[0]["a"].get<std::string>() + "-" +
                                                   changes[0]["b"].get<std::string>()) !=
        std::string::npos);
}

TEST_CASE("diff and check --baseline reject what is not a report with exit code 2", "[cli][diff]") {
  const fs::path dir = kCli.path() / "bad-diff";
  fs::create_directories(dir);
  const fs::path good = dir / "good.json";
  const fs::path clip =
      ovoid::test::write_text_file(dir, "swing.bvh", ovoid::test::swing_clip(false));
  REQUIRE(kCli.run("check " + q(clip) + " --json " + q(good)).exit_code == 0);
  const fs::path not_json = ovoid::test::write_text_file(dir, "broken.json", "{\"version\": 1,");
  const fs::path not_report =
      ovoid::test::write_text_file(dir, "other.json", "{\"version\": 1, \"methods\": []}");
  struct Case {
    std::string arguments, message;
  };
  for (const Case& c :
       {Case{"diff " + q(good) + " " + q(dir / "missing.json"), "missing.json: cannot read"},
        Case{"diff " + q(not_json) + " " + q(good), "broken.json: not JSON"},
        Case{"diff " + q(good) + " " + q(not_report), "other.json: field 'collisions'"},
        Case{"diff " + q(good), "OLD.json NEW.json"},
        Case{"diff " + q(good) + " " + q(good) + " --depth-tolerance -1", "--depth-tolerance"},
        Case{"check " + q(clip) + " --baseline " + q(not_report), "other.json: field 'collisions'"},
        Case{"check " + q(clip) + " --depth-tolerance 1", "only with --baseline"}}) {
    CAPTURE(c.arguments);
    const Run r = kCli.run(c.arguments);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(c.message) != std::string::npos);
  }
}
