// `ovoid render CLIP|SCENE` as a user runs it, on the shipped demo clips: a drawn frame agrees
// with `ovoid check` (read back from the PNG: the limbs drawn red are exactly those check reports
// colliding in that frame), the camera does not depend on the frames asked for, the contact sheet
// tiles the colliding frames, and bad input exits 2 before anything is written. A skinned character
// is drawn as its skin, coloured per triangle by the skin's answer (shared data: cesium_man.glb).
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "anim/scene.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/text.h"
#include "tests/support/cli_run.h"
#include "tests/support/shared_data.h"
#include "view/clip_view.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"render-clip"};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

const std::string kArmSwing = std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_arm_swing.json";

using Pixel = std::array<std::uint8_t, 3>;

long count(const ovoid::render::Image& image, bool (*test)(const Pixel&)) {
  long n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) n += test(image.at(x, y)) ? 1 : 0;
  }
  return n;
}

bool reddish(const Pixel& p) {
  // Red, not amber: green and blue stay together (shading and white highlights keep them equal).
  return p[0] > p[1] + 60 && p[0] > p[2] + 60 && std::abs(int(p[1]) - int(p[2])) < 30;
}
bool amberish(const Pixel& p) {
  return p[0] > p[2] + 60 && p[1] > p[2] + 40;
}
bool bluish(const Pixel& p) {
  return p[2] > p[0] + 30 && p[2] > p[1];
}
bool drawn(const Pixel& p) {
  return p[0] < 245 || p[1] < 245 || p[2] < 245;  // not the white background
}

/// The limbs in a pair whose intervals contain `frame`, from the JSON report of `ovoid check`.
std::set<std::string> colliding_in_check(const nlohmann::json& check, int frame) {
  std::set<std::string> limbs;
  for (const nlohmann::json& c : check["collisions"]) {
    for (const nlohmann::json& interval : c["intervals"]) {
      if (interval[0] <= frame && frame <= interval[1]) {
        limbs.insert(c["a"].get<std::string>());
        limbs.insert(c["b"].get<std::string>());
      }
    }
  }
  return limbs;
}

nlohmann::json check_report(const std::string& clip) {
  const Run r = kCli.run("check '" + clip + "' --json -");
  REQUIRE(r.exit_code == 1);  // the arm swing interpenetrates
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("a rendered frame agrees with check: the limbs drawn red are the colliding ones",
          "[cli][render][clip]") {
  const nlohmann::json check = check_report(kArmSwing);
  REQUIRE(check["collisions"].size() == 3);
  const int frame = check["collisions"][0]["deepest_frame"];
  const std::set<std::string> expected = colliding_in_check(check, frame);
  REQUIRE(expected.size() >= 2);

  // The whole frame: red and blue limbs both drawn.
  const fs::path whole = kCli.fresh("whole"), json = kCli.path() / "whole.json";
  const Run r = kCli.run("render '" + kArmSwing + "' --frame " + std::to_string(frame) + " --out " +
                         whole.string() + " --size 240x180 --no-labels --json " + json.string());
  REQUIRE(r.exit_code == 0);
  char file[32];
  std::snprintf(file, sizeof file, "frame-%05d.png", frame);
  const std::size_t pairs_in_frame = [&] {
    std::size_t n = 0;
    for (const nlohmann::json& c : check["collisions"])
      for (const nlohmann::json& i : c["intervals"]) n += i[0] <= frame && frame <= i[1];
    return n;
  }();
  CHECK(r.out == (whole / file).string() + " colliding " + std::to_string(pairs_in_frame) +
                     " pairs\n" + (whole / "contact-sheet.png").string() +
                     " contact sheet of frames " + std::to_string(frame) + "\n");
  const ovoid::render::Image image = ovoid::render::read_png((whole / file).string());
  CHECK(count(image, reddish) > 100);
  CHECK(count(image, bluish) > 100);

  // Each limb alone, the same camera: red exactly when check reports it colliding in the frame.
  const nlohmann::json doc = nlohmann::json::parse(slurp(json));
  REQUIRE(doc["version"] == 1);
  const std::vector<std::string> names = doc["ellipsoids"];
  REQUIRE(names.size() == 15);
  std::set<std::string> red;
  for (const std::string& name : names) {
    CAPTURE(name);
    const fs::path alone = kCli.fresh("alone-" + name);
    REQUIRE(kCli.run("render '" + kArmSwing + "' --frame " + std::to_string(frame) + " --only " +
                     name + " --out " + alone.string() +
                     " --size 240x180 --supersample 1 --no-labels")
                .exit_code == 0);
    const ovoid::render::Image limb = ovoid::render::read_png((alone / file).string());
    const long pixels = count(limb, drawn), reds = count(limb, reddish);
    REQUIRE(pixels > 10);  // the limb is in view
    CAPTURE(pixels, reds);
    CHECK((reds == 0 || reds > pixels / 2));  // all of a limb is one colour
    if (reds > 0) red.insert(name);
  }
  CHECK(red == expected);
}

TEST_CASE("a frame with no collision has no red pixel, and framing does not depend on the range",
          "[cli][render][clip]") {
  const nlohmann::json check = check_report(kArmSwing);
  REQUIRE(colliding_in_check(check, 1).empty());
  const fs::path one = kCli.fresh("one"), two = kCli.fresh("two");
  const Run r =
      kCli.run("render '" + kArmSwing + "' --frame 1 --out " + one.string() + " --size 240x180");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out == (one / "frame-00001.png").string() + " free\n");
  CHECK(r.err.find("no contact sheet") != std::string::npos);
  CHECK_FALSE(fs::exists(one / "contact-sheet.png"));
  const ovoid::render::Image image = ovoid::render::read_png((one / "frame-00001.png").string());
  CHECK(count(image, reddish) == 0);
  CHECK(count(image, bluish) > 100);
  // The same frame drawn as part of a range: the same bytes (one camera for the whole clip).
  REQUIRE(
      kCli.run("render '" + kArmSwing + "' --frames 0:2 --out " + two.string() + " --size 240x180")
          .exit_code == 0);
  CHECK(slurp(two / "frame-00001.png") == slurp(one / "frame-00001.png"));
  CHECK(fs::exists(two / "frame-00000.png"));
  CHECK(fs::exists(two / "frame-00002.png"));
  CHECK_FALSE(fs::exists(two / "frame-00003.png"));  // A:B is inclusive
}

TEST_CASE(
    "render --all reports per frame the pairs check reports, and the contact sheet tiles them",
    "[cli][render][clip]") {
  const nlohmann::json check = check_report(kArmSwing);
  const fs::path out = kCli.fresh("all"), json = kCli.path() / "all.json";
  const Run r = kCli.run("render '" + kArmSwing + "' --all --out " + out.string() +
                         " --size 96x72 --supersample 1 --no-labels --json " + json.string());
  REQUIRE(r.exit_code == 0);
  const nlohmann::json doc = nlohmann::json::parse(slurp(json));
  const int frames = check["frames"];
  REQUIRE(doc["images"].size() == static_cast<std::size_t>(frames));
  std::vector<int> colliding;
  for (int f = 0; f < frames; ++f) {
    CAPTURE(f);
    std::set<std::pair<std::string, std::string>> expected, got;
    for (const char* list : {"collisions", "contacts"})
      for (const nlohmann::json& c : check[list])
        for (const nlohmann::json& i : c["intervals"])
          if (i[0] <= f && f <= i[1])
            expected.insert({c["a"].get<std::string>(), c["b"].get<std::string>()});
    const nlohmann::json& image = doc["images"][f];
    CHECK(image["frame"] == f);
    for (const nlohmann::json& p : image["pairs"])
      got.insert({p["a"].get<std::string>(), p["b"].get<std::string>()});
    CHECK(got == expected);
    CHECK((image["state"] == "free") == expected.empty());
    if (!expected.empty()) colliding.push_back(f);
  }
  REQUIRE(colliding.size() == 41);
  // 41 colliding frames: 24 evenly spaced tiles, first and last included, in frame order.
  CHECK(r.err.find("24 of the 41 colliding frames") != std::string::npos);
  const nlohmann::json& sheet = doc["contact_sheet"];
  REQUIRE(sheet["tiles"].size() == 24);
  CHECK(sheet["tiles"].front()["frame"] == colliding.front());
  CHECK(sheet["tiles"].back()["frame"] == colliding.back());
  for (std::size_t k = 1; k < 24; ++k)
    CHECK(sheet["tiles"][k - 1]["frame"] < sheet["tiles"][k]["frame"]);
  const ovoid::render::Image tiled = ovoid::render::read_png((out / "contact-sheet.png").string());
  CHECK(tiled.width == 6 * 96 + 7 * 2);
  CHECK(tiled.height == 4 * 72 + 5 * 2);
  // Tile 7 (row 1, column 1) is its frame's image, pixel for pixel (96 px wide: not shrunk).
  const int frame7 = sheet["tiles"][7]["frame"];
  char file[32];
  std::snprintf(file, sizeof file, "frame-%05d.png", frame7);
  const ovoid::render::Image frame = ovoid::render::read_png((out / file).string());
  bool same = true;
  for (int y = 0; y < 72; ++y)
    for (int x = 0; x < 96; ++x) same = same && tiled.at(2 + 98 + x, 2 + 74 + y) == frame.at(x, y);
  CHECK(same);
  const std::vector<std::string> lines = lines_of(r.out);
  REQUIRE(lines.size() == static_cast<std::size_t>(frames) + 1);
  CHECK(lines.back().rfind((out / "contact-sheet.png").string() + " contact sheet of frames " +
                               std::to_string(colliding.front()) + " ",
                           0) == 0);
}

TEST_CASE("render of a clip rejects bad input with exit code 2 and writes nothing",
          "[cli][render][clip]") {
  const fs::path out = kCli.fresh("bad");
  const std::string clip = "'" + kArmSwing + "' --out " + out.string();
  struct Case {
    std::string arguments;
    const char* message;
  };
  const Case cases[] = {
      {"render " + clip, "one of --frame N, --all, --frames A:B"},
      {"render " + clip + " --frame 61", "option '--frame': frame 61 is beyond the clip"},
      {"render " + clip + " --frames 50:70", "option '--frames': frame 70 is beyond the clip"},
      {"render " + clip + " --frames 5:2", "option '--frames'"},
      {"render " + clip + " --frames 5", "option '--frames'"},
      {"render " + clip + " --frame -1", "option '--frame'"},
      {"render " + clip + " --frame 1 --all", "give exactly one"},
      {"render " + clip + " --frame 1 --frames 1:2", "give exactly one"},
      {"render " + clip + " --frame 1 --camera fisheye", "option '--camera'"},
      {"render " + clip + " --frame 1 --only Nose", "option '--only': no ellipsoid named 'Nose'"},
      {"render /nonexistent/clip.bvh --out " + out.string() + " --frame 0",
       "/nonexistent/clip.bvh"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.arguments);
    const Run r = kCli.run(c.arguments);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("render uses the scene's camera unless --camera is given, and --bones draws bones",
          "[cli][render][clip]") {
  // demo_arm_swing.json says "camera": {"preset": "front"}.
  const fs::path plain = kCli.fresh("plain"), front = kCli.fresh("front"), iso = kCli.fresh("iso"),
                 bones = kCli.fresh("bones");
  const std::string frame = " --frame 30 --size 160x120 --supersample 1 --out ";
  REQUIRE(kCli.run("render '" + kArmSwing + "'" + frame + plain.string()).exit_code == 0);
  REQUIRE(kCli.run("render '" + kArmSwing + "'" + frame + front.string() + " --camera front")
              .exit_code == 0);
  REQUIRE(
      kCli.run("render '" + kArmSwing + "'" + frame + iso.string() + " --camera iso").exit_code ==
      0);
  REQUIRE(kCli.run("render '" + kArmSwing + "'" + frame + bones.string() + " --bones").exit_code ==
          0);
  const std::string file = "frame-00030.png";
  CHECK(slurp(plain / file) == slurp(front / file));
  CHECK(slurp(plain / file) != slurp(iso / file));
  // Bones: dark grey line pixels that the solid drawing does not have (markers are near-black).
  auto dark_grey = [](const Pixel& p) {
    return p[0] > 20 && p[0] < 90 && std::abs(int(p[0]) - int(p[1])) < 12 &&
           std::abs(int(p[1]) - int(p[2])) < 12;
  };
  const ovoid::render::Image with = ovoid::render::read_png((bones / file).string()),
                             without = ovoid::render::read_png((plain / file).string());
  CHECK(count(with, dark_grey) > count(without, dark_grey) + 20);

  // A bad camera in the scene file: exit 2 naming the file and key, nothing written.
  const fs::path scene = kCli.path() / "bad-camera.json", out = kCli.fresh("bad-camera");
  nlohmann::json doc = nlohmann::json::parse(slurp(kArmSwing));
  doc["characters"][0]["clip"] = std::string(OVOID_SOURCE_DIR) + "/assets/clips/" +
                                 doc["characters"][0]["clip"].get<std::string>();
  doc["camera"] = {{"preset", "fisheye"}};
  std::ofstream(scene) << doc.dump(2);
  const Run r = kCli.run("render '" + scene.string() + "' --frame 0 --out " + out.string());
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("bad-camera.json: key 'camera.preset'") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("check rejects the scene cameras that render rejects", "[cli][render][clip][camera]") {
  // The camera is part of the scene file: read and checked when the scene is loaded, so every
  // command that loads the scene gives the same error (exit 2, naming the file and key).
  nlohmann::json doc = nlohmann::json::parse(slurp(kArmSwing));
  doc["characters"][0]["clip"] = std::string(OVOID_SOURCE_DIR) + "/assets/clips/" +
                                 doc["characters"][0]["clip"].get<std::string>();
  const auto [camera, key] = GENERATE(
      std::make_pair(nlohmann::json{{"preset", "fisheye"}}, std::string("camera.preset")),
      std::make_pair(nlohmann::json{{"position", {0, 0, 1}}, {"target", {0, 0, 1}}},
                     std::string("camera.target")),
      std::make_pair(nlohmann::json{{"position", {0, 0, 500}}, {"target", {0, 0, 0}}, {"fov", 0}},
                     std::string("camera.fov")),
      std::make_pair(nlohmann::json{{"up", {0, 0, 1}}}, std::string("camera.position")));
  CAPTURE(camera.dump(), key);
  doc["camera"] = camera;
  const fs::path scene = kCli.path() / "bad-camera-check.json";
  std::ofstream(scene) << doc.dump(2);
  const std::string expected = "bad-camera-check.json: key '" + key + "'";
  const Run check = kCli.run("check '" + scene.string() + "'");
  CHECK(check.exit_code == 2);
  CHECK(check.err.find(expected) != std::string::npos);
  const fs::path out = kCli.fresh("bad-camera-check");
  const Run render = kCli.run("render '" + scene.string() + "' --frame 0 --out " + out.string());
  CHECK(render.exit_code == 2);
  CHECK(render.err.find(expected) != std::string::npos);
}

TEST_CASE("a scene's camera presets are the renderer's presets", "[cli][render][camera]") {
  // anim/ cannot include render/, so it keeps its own list of the names a scene file may give.
  std::string names;
  for (const char* name : ovoid::anim::kCameraPresets) {
    CAPTURE(name);
    const std::optional<ovoid::render::CameraPreset> preset =
        ovoid::render::parse_camera_preset(name);
    REQUIRE(preset);
    CHECK(std::string(ovoid::render::to_string(*preset)) == name);
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  CHECK(names == ovoid::render::camera_preset_names());
}

TEST_CASE("render --fps samples the clip as check --fps does", "[cli][render][clip]") {
  const Run check = kCli.run("check '" + kArmSwing + "' --fps 60 --json -");
  REQUIRE(check.exit_code == 1);
  const nlohmann::json report = nlohmann::json::parse(check.out);
  const int frames = report["frames"];
  REQUIRE(frames == 121);  // 2 s at 60 fps
  const fs::path out = kCli.fresh("fps"), json = kCli.path() / "fps.json";
  REQUIRE(kCli.run("render '" + kArmSwing + "' --fps 60 --frames 0:120 --out " + out.string() +
                   " --size 32x24 --supersample 1 --json " + json.string())
              .exit_code == 0);
  const nlohmann::json doc = nlohmann::json::parse(slurp(json));
  REQUIRE(doc["images"].size() == 121);
  for (int f = 0; f < frames; ++f) {
    CAPTURE(f);
    std::set<std::pair<std::string, std::string>> expected, got;
    for (const char* list : {"collisions", "contacts"})
      for (const nlohmann::json& c : report[list])
        for (const nlohmann::json& i : c["intervals"])
          if (i[0] <= f && f <= i[1])
            expected.insert({c["a"].get<std::string>(), c["b"].get<std::string>()});
    for (const nlohmann::json& p : doc["images"][f]["pairs"])
      got.insert({p["a"].get<std::string>(), p["b"].get<std::string>()});
    CHECK(got == expected);
  }
  CHECK(doc["images"][120]["time"].get<double>() == Approx(2.0));
  const Run beyond = kCli.run("render '" + kArmSwing + "' --fps 60 --frame 121 --out " +
                              kCli.fresh("fps-bad").string());
  CHECK(beyond.exit_code == 2);
  CHECK(beyond.err.find("frame 121 is beyond the clip (frames 0:120, 121 at 60 fps)") !=
        std::string::npos);
  const Run negative = kCli.run("render '" + kArmSwing + "' --fps -3 --frame 1 --out " +
                                kCli.fresh("fps-bad").string());
  CHECK(negative.exit_code == 2);
  CHECK(negative.err.find("option '--fps'") != std::string::npos);
  CHECK_FALSE(fs::exists(kCli.path() / "fps-bad"));
}

// --- skinned characters: the deformed skin, coloured by the skin's answer ------------------------

namespace {

/// The frames of a check report's intervals in `list` ("collisions" or "contacts").
std::set<int> frames_in(const nlohmann::json& report, const char* list) {
  std::set<int> frames;
  for (const nlohmann::json& c : report[list])
    for (const nlohmann::json& i : c["intervals"])
      for (int f = i[0]; f <= i[1].get<int>(); ++f) frames.insert(f);
  return frames;
}

/// Bluer than the neutral skin, which is redder than blue: a blue ellipsoid over it, translucent.
bool bluer(const Pixel& p) {
  return p[2] > p[0] + 8;
}

std::string frame_file(int frame) {
  char file[32];
  std::snprintf(file, sizeof file, "frame-%05d.png", frame);
  return file;
}

}  // namespace

TEST_CASE("render draws a skinned character as its skin, red where check reports a skin collision",
          "[cli][render][clip][skin][data]") {
  const std::string man = ovoid::test::shared_data("cesium_man.glb");
  const Run c = kCli.run("check '" + man + "' --json -");
  REQUIRE(c.exit_code == 1);
  const nlohmann::json check = nlohmann::json::parse(c.out);
  REQUIRE(!check["collisions"].empty());
  // The deepest skin collision of the clip.
  nlohmann::json deepest = check["collisions"][0];
  for (const nlohmann::json& p : check["collisions"]) {
    CHECK(p["level"] == "skin");
    if (p["max_depth"].get<double>() > deepest["max_depth"].get<double>()) deepest = p;
  }
  const int frame = deepest["deepest_frame"];
  CAPTURE(frame, deepest.dump());

  const fs::path skin = kCli.fresh("skin-collision");
  REQUIRE(kCli.run("render '" + man + "' --frame " + std::to_string(frame) + " --out " +
                   skin.string() + " --size 240x180")
              .exit_code == 0);
  const ovoid::render::Image image = ovoid::render::read_png((skin / frame_file(frame)).string());
  CHECK(count(image, drawn) > 2000);  // the skin is drawn, not a few ellipsoids' outlines
  CHECK(count(image, reddish) > 20);  // the colliding regions' triangles
  CHECK(count(image, bluer) == 0);    // no ellipsoid without --ellipsoids

  // --ellipsoids adds the regions' ellipsoids, translucent: the free ones blue over the skin.
  const fs::path with = kCli.fresh("skin-ellipsoids");
  REQUIRE(kCli.run("render '" + man + "' --frame " + std::to_string(frame) + " --ellipsoids" +
                   " --out " + with.string() + " --size 240x180")
              .exit_code == 0);
  const ovoid::render::Image both = ovoid::render::read_png((with / frame_file(frame)).string());
  CHECK(count(both, bluer) > 500);
  CHECK(count(both, reddish) > 20);
}

TEST_CASE("render of a skin frame with no collision and no contact has no red or amber pixel",
          "[cli][render][clip][skin][data]") {
  const std::string man = ovoid::test::shared_data("cesium_man.glb");
  const Run c = kCli.run("check '" + man + "' --json -");
  const nlohmann::json check = nlohmann::json::parse(c.out);
  const std::set<int> collisions = frames_in(check, "collisions"),
                      contacts = frames_in(check, "contacts");
  int clean = -1;
  for (int f = 0; f < check["frames"].get<int>() && clean < 0; ++f) {
    if (!collisions.count(f) && !contacts.count(f)) clean = f;
  }
  REQUIRE(clean >= 0);
  CAPTURE(clean);
  const fs::path out = kCli.fresh("skin-clean"), json = kCli.path() / "skin-clean.json";
  REQUIRE(kCli.run("render '" + man + "' --frame " + std::to_string(clean) + " --out " +
                   out.string() + " --size 240x180 --json " + json.string())
              .exit_code == 0);
  CHECK(nlohmann::json::parse(slurp(json))["images"][0]["state"] == "free");
  const ovoid::render::Image image = ovoid::render::read_png((out / frame_file(clean)).string());
  CHECK(count(image, drawn) > 2000);
  CHECK(count(image, reddish) == 0);
  CHECK(count(image, amberish) == 0);
}

TEST_CASE("render colours a skin per triangle by its regions' states, the worse across regions",
          "[cli][render][clip][skin]") {
  using ovoid::render::ContactState;
  // Names 0..4: 0-1 collide, 2-3 touch, 4 is free.
  ovoid::view::ClipFrame f{0, {}, {}, {}, {}};
  ovoid::Contact zero{};
  zero.point = zero.normal = zero.plane.normal = Eigen::Vector3d::Zero();
  ovoid::anim::FrameContact collide, touch;
  collide.contact = touch.contact = zero;
  collide.a = 0, collide.b = 1, collide.collision = true;
  touch.a = 2, touch.b = 3, touch.collision = false;
  f.contacts = {collide, touch};
  ovoid::view::ClipSkin skin;
  for (int i = 0; i < 7; ++i) skin.positions.emplace_back(i, i % 2, 0.5 * i);
  skin.vertex_names = {0, 1, 2, 3, 4, 4, 4};
  skin.triangles = {{0, 4, 5}, {2, 4, 5}, {4, 5, 6}, {0, 2, 4}, {3, 5, 6}, {1, 3, 6}};
  f.skins.push_back(skin);
  for (int i = 0; i < 5; ++i)
    f.world.emplace_back(Eigen::Vector3d(i, 0, 0), Eigen::Quaterniond::Identity(),
                         Eigen::Vector3d(1, 1, 1));
  const std::vector<char> shown(5, 1);
  const ovoid::render::Camera camera{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 30};

  auto same = [](ovoid::render::Color x, ovoid::render::Color y) {
    return x.r == y.r && x.g == y.g && x.b == y.b;
  };
  const ovoid::render::Scene plain = ovoid::view::frame_scene_of(f, shown, false, camera, 0.1);
  REQUIRE(plain.meshes.size() == 3);
  const ovoid::render::Color expected[3] = {ovoid::render::kMeshColor,
                                            ovoid::render::state_color(ContactState::Touching),
                                            ovoid::render::state_color(ContactState::Colliding)};
  const std::size_t triangles[3] = {1, 2, 3};  // neutral {4,5,6}; amber {2,4,5} {3,5,6};
                                               // red {0,4,5} {0,2,4} {1,3,6}
  for (int k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(same(plain.meshes[k].color, expected[k]));
    CHECK(plain.meshes[k].triangles.size() == triangles[k]);
    CHECK(plain.meshes[k].vertices.size() == skin.positions.size());
    CHECK(plain.meshes[k].opacity == 1.0f);
  }
  CHECK(plain.ellipsoids.empty());  // the skin's regions' ellipsoids only on request

  const ovoid::render::Scene both = ovoid::view::frame_scene_of(f, shown, false, camera, 0.1, true);
  CHECK(both.meshes.size() == 3);
  REQUIRE(both.ellipsoids.size() == 5);
  for (const ovoid::render::EllipsoidShape& e : both.ellipsoids)
    CHECK(e.opacity == ovoid::view::kSkinEllipsoidOpacity);
  CHECK(same(both.ellipsoids[0].color, ovoid::render::state_color(ContactState::Colliding)));
  CHECK(same(both.ellipsoids[2].color, ovoid::render::state_color(ContactState::Touching)));
  CHECK(same(both.ellipsoids[4].color, ovoid::render::state_color(ContactState::Free)));

  // --only 0: the triangles on region 0, both red.
  std::vector<char> only(5, 0);
  only[0] = 1;
  const ovoid::render::Scene one = ovoid::view::frame_scene_of(f, only, false, camera, 0.1);
  REQUIRE(one.meshes.size() == 1);
  CHECK(same(one.meshes[0].color, ovoid::render::state_color(ContactState::Colliding)));
  CHECK(one.meshes[0].triangles.size() == 2);
}

TEST_CASE("render writes words by default: the caption and the pairs, nothing with --no-labels",
          "[cli][render][clip][text]") {
  if (!ovoid::render::font_available()) {
    std::cout << "SKIP: no font file (Debian: fonts-dejavu-core)\n";
    std::exit(ovoid::test::kSkipExitCode);
  }
  const nlohmann::json check = check_report(kArmSwing);
  const int frame = check["collisions"][0]["deepest_frame"];
  const fs::path with = kCli.fresh("labels-on"), without = kCli.fresh("labels-off");
  const fs::path json = kCli.path() / "labels.json";
  REQUIRE(kCli.run("render '" + kArmSwing + "' --frame " + std::to_string(frame) + " --out " +
                   with.string() + " --size 320x240 --json " + json.string())
              .exit_code == 0);
  REQUIRE(kCli.run("render '" + kArmSwing + "' --frame " + std::to_string(frame) + " --out " +
                   without.string() + " --size 320x240 --no-labels")
              .exit_code == 0);
  CHECK(nlohmann::json::parse(slurp(json))["labels"] == true);
  char file[32];
  std::snprintf(file, sizeof file, "frame-%05d.png", frame);
  const ovoid::render::Image on = ovoid::render::read_png((with / file).string());
  const ovoid::render::Image off = ovoid::render::read_png((without / file).string());
  // The caption at the top left is dark text on the white background of the unlabelled frame.
  long caption = 0, elsewhere = 0;
  for (int y = 0; y < on.height; ++y) {
    for (int x = 0; x < on.width; ++x) {
      if (on.at(x, y) == off.at(x, y)) continue;
      (y < 20 ? caption : elsewhere) += 1;
    }
  }
  CHECK(caption > 100);
  CHECK(elsewhere > 50);  // the colliding pairs' names beside their contact points
  const Run both = kCli.run("render '" + kArmSwing + "' --frame 1 --out " +
                            kCli.fresh("labels-both").string() + " --labels --no-labels");
  CHECK(both.exit_code == 2);
  CHECK(both.err.find("'--no-labels'") != std::string::npos);
}

TEST_CASE("the follow camera keeps a walking character over half the frame high, moving smoothly",
          "[cli][render][clip][camera][data]") {
  const std::string clip = ovoid::test::shared_data("cmu_131_02_mj_start_walk_stop.bvh");
  const ovoid::anim::Scene scene = ovoid::anim::load_scene_or_clip(clip);
  const double fps = 10;
  const ovoid::view::ClipRun run = ovoid::view::check_clip(scene, 0, 1000000, false, fps);
  REQUIRE(ovoid::view::clip_travels(run));
  REQUIRE(ovoid::view::default_framing(scene, run) == ovoid::view::CameraFraming::Follow);
  const std::vector<ovoid::render::Camera> cameras = ovoid::view::frame_cameras(
      scene, std::nullopt, ovoid::view::CameraFraming::Follow, run, 4.0 / 3.0);
  REQUIRE(cameras.size() == run.frame_boxes.size());
  // Premise (view/clip_view.h): the target is a centred moving average of the boxes' centres, so
  // it never steps further than the centre's largest step; the distance D changes by at most
  // (max d - min d) / (2h + 1) a frame (h = 5 frames at 10 fps), d the per-frame framing distance,
  // and D >= d everywhere, so by less than max D / 11.
  double centre_step = 0;
  for (std::size_t k = 1; k < run.frame_boxes.size(); ++k) {
    const Eigen::Vector3d a = (run.frame_boxes[k - 1].min + run.frame_boxes[k - 1].max) / 2;
    const Eigen::Vector3d b = (run.frame_boxes[k].min + run.frame_boxes[k].max) / 2;
    centre_step = std::max(centre_step, (b - a).norm());
  }
  double d_max = 0;
  for (const ovoid::render::Camera& c : cameras) d_max = std::max(d_max, (c.eye - c.target).norm());
  for (std::size_t k = 1; k < cameras.size(); ++k) {
    CAPTURE(k);
    CHECK((cameras[k].target - cameras[k - 1].target).norm() <= centre_step * (1 + 1e-12));
    const double dd = std::abs((cameras[k].eye - cameras[k].target).norm() -
                               (cameras[k - 1].eye - cameras[k - 1].target).norm());
    CHECK(dd <= d_max / 11 * (1 + 1e-9));
  }
  // Drawn: the character's rows of ink fill at least half of every frame's height; the fixed
  // whole-clip framing leaves it small.
  const auto fill = [&](const std::string& camera) {
    const fs::path out = kCli.fresh("follow-" + camera);
    const Run r = kCli.run("render '" + clip + "' --fps 10 --all --size 320x240 --no-labels " +
                           "--camera " + camera + " --out " + out.string());
    REQUIRE(r.exit_code == 0);
    double lowest = 1;
    for (std::size_t k = 0; k < cameras.size(); ++k) {
      char file[32];
      std::snprintf(file, sizeof file, "frame-%05d.png", static_cast<int>(k));
      const ovoid::render::Image image = ovoid::render::read_png((out / file).string());
      int top = image.height, bottom = -1;
      for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
          const Pixel p = image.at(x, y);
          if (p[0] < 250 || p[1] < 250 || p[2] < 250) top = std::min(top, y), bottom = y;
        }
      }
      lowest = std::min(lowest, double(bottom - top + 1) / image.height);
    }
    return lowest;
  };
  const double follow = fill("follow"), fixed = fill("fixed");
  CAPTURE(follow, fixed);
  CHECK(follow >= 0.5);
  CHECK(fixed < follow);
}

TEST_CASE("render --time draws the instant: a colliding frame's time is colliding, a free one free",
          "[cli][render][clip]") {
  const nlohmann::json check = check_report(kArmSwing);
  const double fps = check["fps"].get<double>(), start = check["start_time"].get<double>();
  int colliding = -1, free_frame = -1;
  for (int k = 1; k < check["frames"].get<int>(); ++k) {
    if (colliding < 0 && !colliding_in_check(check, k).empty()) colliding = k;
    if (free_frame < 0 && colliding_in_check(check, k).empty()) free_frame = k;
  }
  REQUIRE(colliding > 0);
  REQUIRE(free_frame > 0);
  for (const int k : {colliding, free_frame}) {
    CAPTURE(k);
    const fs::path dir = kCli.fresh("time");
    std::ostringstream t;
    t.precision(17);
    t << start + k / fps;
    const Run r = kCli.run("render '" + kArmSwing + "' --time " + t.str() + " --out " +
                           dir.string() + " --size 160x120");
    REQUIRE(r.exit_code == 0);
    const bool says_colliding = r.out.find("colliding") != std::string::npos;
    CHECK(says_colliding == (k == colliding));
  }
  const Run bad =
      kCli.run("render '" + kArmSwing + "' --time 1e9 --out " + kCli.fresh("time-bad").string());
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--time") != std::string::npos);
}
