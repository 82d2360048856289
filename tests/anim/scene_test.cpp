// Scene files: every error names its key; a written rig loads back to the same ellipsoids.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "anim/scene.h"
#include "core/error.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;

constexpr ovoid::test::TempDir kTmp{"scene"};

/// A small BVH: Hips → Spine → Head, and two arms, in cm.
const char* kClip =
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 90 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
    "Xrotation Yrotation\n"
    " JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "  JOINT Head\n  {\n   OFFSET 0 50 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n   End "
    "Site\n   {\n    OFFSET 0 20 0\n   }\n  }\n"
    "  JOINT LeftArm\n  {\n   OFFSET 20 45 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n   End "
    "Site\n   {\n    OFFSET 30 0 0\n   }\n  }\n"
    "  JOINT RightArm\n  {\n   OFFSET -20 45 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n   "
    "End Site\n   {\n    OFFSET -30 0 0\n   }\n  }\n"
    " }\n}\nMOTION\nFrames: 2\nFrame Time: 0.033333\n"
    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n";

std::string scene_with(const std::string& character_extra, const std::string& top_extra = "") {
  kTmp.write("small.bvh", kClip);
  return "{\"version\": 1, \"characters\": [{\"clip\": \"small.bvh\"" + character_extra + "}]" +
         top_extra + "}";
}

void require_error(const std::string& text, const std::string& fragment) {
  const std::string path = kTmp.write("bad.json", text);
  CAPTURE(text);
  REQUIRE_THROWS_AS(ovoid::anim::load_scene(path), ovoid::InputError);
  REQUIRE_THROWS_WITH(ovoid::anim::load_scene(path),
                      Catch::Matchers::Contains(fragment) && Catch::Matchers::Contains(path));
}

}  // namespace

TEST_CASE("scene file errors name the key", "[anim][scene]") {
  require_error(scene_with("", ", \"colour\": 3"), "'colour': unknown key");
  require_error(scene_with(", \"placment\": {}"), "'characters[0].placment': unknown key");
  require_error(scene_with(", \"ellipsoids\": {\"Head\": {\"radius\": 3}}"),
                "'characters[0].ellipsoids.Head.radius'");
  require_error(scene_with(", \"ellipsoids\": {\"Tail\": {\"radii\": [1, 2, 3]}}"),
                "no joint named 'Tail'");
  require_error(scene_with(", \"ellipsoids\": {\"Head\": {\"radii\": [1, -2, 3]}}"),
                "characters[0].ellipsoids.Head.radii");
  require_error(scene_with(", \"extra_ellipsoids\": [{\"bone\": \"Nope\", \"radii\": [1, 1, 1]}]"),
                "'characters[0].extra_ellipsoids[0].bone': no joint named 'Nope'");
  require_error(scene_with("", ", \"ignore\": [[\"Head\", \"LeftFoot\"]]"),
                "'ignore[0][1]': no ellipsoid named 'LeftFoot'");
  require_error(scene_with(", \"placement\": {\"rotation\": [0, 0, 0, 0]}"),
                "characters[0].placement.rotation");
  require_error(scene_with(", \"scale\": \"big\""), "'characters[0].scale': expected a number");
  require_error("{\"version\": 2, \"characters\": []}", "'version'");
  require_error("{\"characters\": []}", "'version': missing");
  require_error("{\"version\": 1, \"characters\": [{\"clip\": \"absent.bvh\"}]}",
                "'characters[0].clip'");
  require_error("{\"version\": 1, ", "not valid JSON");
}

TEST_CASE("overrides and extras change the generated rig as documented", "[anim][scene]") {
  const ovoid::anim::Scene base = ovoid::anim::load_scene(kTmp.write("base.json", scene_with("")));
  const ovoid::anim::Scene edited = ovoid::anim::load_scene(kTmp.write(
      "edited.json", scene_with(", \"ellipsoids\": {\"LeftArm\": {\"radii_scale\": [1, 2, 0.5]}, "
                                "\"RightArm\": {\"enabled\": false}},"
                                " \"extra_ellipsoids\": [{\"name\": \"Bag\", \"bone\": "
                                "\"LeftArm\", \"center\": [30, -10, 0], \"radii\": [5, 10, 5]}]")));
  auto find = [](const ovoid::anim::Scene& s,
                 const std::string& name) -> const ovoid::anim::RigEllipsoid* {
    for (const ovoid::anim::RigEllipsoid& e : s.characters[0].rig.ellipsoids) {
      if (e.name == name) return &e;
    }
    return nullptr;
  };
  REQUIRE(find(base, "LeftArm") != nullptr);
  REQUIRE(find(edited, "LeftArm") != nullptr);
  CHECK((find(edited, "LeftArm")->radii -
         find(base, "LeftArm")->radii.cwiseProduct(Eigen::Vector3d(1, 2, 0.5)))
            .norm() < 1e-12);
  CHECK(find(base, "RightArm") != nullptr);
  CHECK(find(edited, "RightArm") == nullptr);
  const ovoid::anim::RigEllipsoid* bag = find(edited, "LeftArm#1");
  REQUIRE(bag != nullptr);
  CHECK(bag->center == Eigen::Vector3d(30, -10, 0));
}

TEST_CASE("a rig written by scene_to_json loads back to the same ellipsoids", "[anim][scene]") {
  const ovoid::anim::Scene scene = ovoid::anim::scene_from_clip(kTmp.write("small.bvh", kClip));
  const std::string out = (kTmp.path() / "sub" / "rig.json").string();
  fs::create_directories(kTmp.path() / "sub");
  std::ofstream(out) << ovoid::anim::scene_to_json(scene, out).dump(2);
  const ovoid::anim::Scene back = ovoid::anim::load_scene(out);
  REQUIRE(back.characters.size() == 1);
  const auto& a = scene.characters[0].rig.ellipsoids;
  const auto& b = back.characters[0].rig.ellipsoids;
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() >= 4);
  for (const ovoid::anim::RigEllipsoid& e : a) {
    const auto it = std::find_if(
        b.begin(), b.end(), [&](const ovoid::anim::RigEllipsoid& f) { return f.name == e.name; });
    REQUIRE(it != b.end());
    CHECK(it->joint == e.joint);
    CHECK((it->center - e.center).norm() < 1e-12);
    CHECK((it->radii - e.radii).norm() < 1e-12);
    CHECK(it->rotation.angularDistance(e.rotation) < 1e-12);
  }
}

TEST_CASE("the segment rig follows the bone: centred on the segment, long axis along it",
          "[anim][rig]") {
  const ovoid::anim::Scene scene = ovoid::anim::scene_from_clip(kTmp.write("small.bvh", kClip));
  for (const ovoid::anim::RigEllipsoid& e : scene.characters[0].rig.ellipsoids) {
    if (e.name != "LeftArm") continue;
    CHECK((e.center - Eigen::Vector3d(15, 0, 0)).norm() < 1e-9);  // midpoint of the 30 cm segment
    const Eigen::Vector3d axis = e.rotation * Eigen::Vector3d::UnitX();
    CHECK(std::abs(std::abs(axis.x()) - 1) < 1e-9);
    CHECK(e.radii.x() > 15);  // half the length plus a margin
    CHECK(e.radii.y() < e.radii.x());
  }
  CHECK(ovoid::anim::body_part("LeftForeArm", "LeftHand") == ovoid::anim::BodyPart::ForeArm);
  CHECK(ovoid::anim::body_part("LeftShoulder", "LeftArm") == ovoid::anim::BodyPart::Clavicle);
  CHECK(ovoid::anim::body_part("LeftShoulder", "LeftElbow") == ovoid::anim::BodyPart::UpperArm);
  CHECK(ovoid::anim::body_part("Bip01 L Unterarm", "Bip01 L Hand") ==
        ovoid::anim::BodyPart::ForeArm);
  CHECK(ovoid::anim::body_part("Bip01 Kopf", "Bip01 KopfNub") == ovoid::anim::BodyPart::Head);
  CHECK(ovoid::anim::body_part("rShldr", "rForeArm") == ovoid::anim::BodyPart::UpperArm);
  CHECK(ovoid::anim::body_part("mixamorig:LeftUpLeg", "mixamorig:LeftLeg") ==
        ovoid::anim::BodyPart::Thigh);
  CHECK(ovoid::anim::side_of("lHand") == 1);
  CHECK(ovoid::anim::side_of("RightHip") == -1);
  CHECK(ovoid::anim::side_of("lowerback") == 0);
}

TEST_CASE("a bad camera is a load error naming its key", "[anim][scene][camera]") {
  const auto camera = [](const std::string& spec) {
    return scene_with("", ", \"camera\": " + spec);
  };
  require_error(camera("{\"preset\": \"fisheye\"}"),
                "'camera.preset': 'fisheye' is not a preset (front, side, top, iso)");
  require_error(camera("{\"preset\": 3}"), "'camera.preset': expected a string");
  require_error(camera("{\"preset\": \"front\", \"fov\": 40}"),
                "'camera.fov': not allowed with a preset");
  require_error(camera("{\"zoom\": 2}"), "'camera.zoom': unknown key");
  require_error(camera("{\"target\": [0, 0, 0]}"), "'camera.position': missing");
  require_error(camera("{\"position\": [0, 0, 5]}"), "'camera.target': missing");
  require_error(camera("{\"position\": [0, 0], \"target\": [0, 0, 0]}"),
                "'camera.position': expected an array of 3 numbers");
  require_error(camera("{\"position\": [1, 2, 3], \"target\": [1, 2, 3]}"),
                "'camera.target': coincides with camera.position");
  require_error(camera("{\"position\": [0, 5, 0], \"target\": [0, 0, 0]}"),
                "'camera.up': zero or parallel to the view direction");
  require_error(camera("{\"position\": [0, 0, 5], \"target\": [0, 0, 0], \"fov\": 180}"),
                "'camera.fov': expected degrees in (0, 180)");
  require_error(camera("[1, 2]"), "'camera': expected an object");
}

TEST_CASE("a camera is read when the scene is loaded and written back by scene_to_json",
          "[anim][scene][camera]") {
  using ovoid::anim::CameraSpec;
  SECTION("none") {
    CHECK(ovoid::anim::load_scene(kTmp.write("c.json", scene_with(""))).camera.kind ==
          CameraSpec::Kind::Default);
  }
  SECTION("a preset") {
    const ovoid::anim::Scene s = ovoid::anim::load_scene(
        kTmp.write("c.json", scene_with("", ", \"camera\": {\"preset\": \"top\"}")));
    CHECK(s.camera.kind == CameraSpec::Kind::Preset);
    CHECK(s.camera.preset == "top");
  }
  SECTION("position and target, up and fov defaulted, and back") {
    const ovoid::anim::Scene s = ovoid::anim::load_scene(kTmp.write(
        "c.json",
        scene_with("", ", \"camera\": {\"position\": [1, 2, 300], \"target\": [1, 2, 0]}")));
    REQUIRE(s.camera.kind == CameraSpec::Kind::LookAt);
    CHECK(s.camera.position == Eigen::Vector3d(1, 2, 300));
    CHECK(s.camera.target == Eigen::Vector3d(1, 2, 0));
    CHECK(s.camera.up == Eigen::Vector3d::UnitY());
    CHECK(s.camera.fov_degrees == 30.0);
    const std::string out = (kTmp.path() / "camera-rig.json").string();
    std::ofstream(out) << ovoid::anim::scene_to_json(s, out).dump(2);
    const ovoid::anim::Scene back = ovoid::anim::load_scene(out);
    CHECK(back.camera.kind == CameraSpec::Kind::LookAt);
    CHECK(back.camera.position == s.camera.position);
    CHECK(back.camera.target == s.camera.target);
    CHECK(back.camera.up == s.camera.up);
    CHECK(back.camera.fov_degrees == s.camera.fov_degrees);
  }
}
