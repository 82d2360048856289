// BVH import and forward kinematics against positions computed by hand, for the rotation orders
// ZXY, ZYX and XYZ (BVH composes a joint's rotations in the order its CHANNELS line lists them:
// R = R_first · R_second · R_third acting on column vectors), CRLF files, mixed orders in one
// file, a header frame count that disagrees with the rows, and sampling between frames.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "anim/bvh.h"
#include "anim/clip.h"
#include "anim/import.h"
#include "anim/skeleton.h"
#include "core/error.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::WithinAbs;
using ovoid::anim::Character;

constexpr ovoid::test::TempDir kTmp{"anim"};

/// A root with 6 channels (position, then rotations in `order`) and a child 1 unit along +z
/// with 3 rotation channels in `order`, then an end site 1 unit along +z of the child.
std::string chain_bvh(const std::string& order, const std::string& row, int frames = 1) {
  std::string axes;
  for (char c : order) axes += std::string(" ") + c + "rotation";
  std::string text =
      "HIERARCHY\nROOT Root\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition" + axes +
      "\n  JOINT Child\n  {\n    OFFSET 0 0 1\n    CHANNELS 3" + axes +
      "\n    End Site\n    {\n      OFFSET 0 0 1\n    }\n  }\n}\nMOTION\nFrames: " +
      std::to_string(frames) + "\nFrame Time: 0.5\n";
  for (int f = 0; f < frames; ++f) text += row + "\n";
  return text;
}

Eigen::Vector3d joint_position(const Character& c, const std::string& name, double t) {
  const ovoid::anim::Pose pose = ovoid::anim::sample(c.skeleton, c.clips.at(0), t);
  const std::vector<Eigen::Affine3d> world = ovoid::anim::forward_kinematics(c.skeleton, pose);
  return world.at(*c.skeleton.find_joint(name)).translation();
}

/// ovoid reads BVH in double (anim/bvh.h): positions of a few units are good to a few double
/// ulps (assimp's single-precision route needed 1e-5 here).
constexpr double kPositionTolerance = 1e-13;

void require_near(const Eigen::Vector3d& got, const Eigen::Vector3d& want) {
  CAPTURE(got.transpose(), want.transpose());
  REQUIRE((got - want).norm() < kPositionTolerance);
}

}  // namespace

TEST_CASE("BVH forward kinematics matches hand-computed positions for three rotation orders",
          "[anim][bvh]") {
  // Root at (1, 2, 3); root rotation 90° about its first axis and 90° about its second; child the
  // same. Hand computation with Rx(90): y→z, z→-y; Ry(90): z→x, x→-z; Rz(90): x→y, y→-x.
  SECTION("ZXY: R = Rz Rx Ry") {
    // Root: Z=90, X=90, Y=0. Child offset (0,0,1): Ry → (0,0,1); Rx → (0,-1,0); Rz → (1,0,0).
    // Child joint at (1,2,3) + (1,0,0) = (2,2,3). The child's rotation is the identity (all 0),
    // so the end site (0,0,1) in the child's frame is rotated by the root's R: (1,0,0) again.
    const Character c = ovoid::anim::import_character(
        kTmp.write("zxy.bvh", chain_bvh("ZXY", "1 2 3 90 90 0 0 0 0")));
    require_near(joint_position(c, "Child", 0), {2, 2, 3});
    require_near(joint_position(c, "EndSite_Child", 0), {3, 2, 3});
  }
  SECTION("ZYX: R = Rz Ry Rx") {
    // Root: Z=0, Y=90, X=90: Rx (0,0,1) → (0,-1,0); Ry (0,-1,0) → (0,-1,0); Rz id → (0,-1,0).
    // Child at (1,1,3). Child rotation Z=90 (only): end site (0,0,1) → Rz (0,0,1) → root R:
    // Rx (0,0,1) → (0,-1,0) → Ry → (0,-1,0): end at (1,0,3).
    const Character c = ovoid::anim::import_character(
        kTmp.write("zyx.bvh", chain_bvh("ZYX", "1 2 3 0 90 90 90 0 0")));
    require_near(joint_position(c, "Child", 0), {1, 1, 3});
    require_near(joint_position(c, "EndSite_Child", 0), {1, 0, 3});
  }
  SECTION("XYZ: R = Rx Ry Rz") {
    // Root: X=90, Y=90, Z=0: Rz id; Ry (0,0,1) → (1,0,0); Rx (1,0,0) → (1,0,0). Child at (2,2,3).
    // Child: X=0, Y=0, Z=90: Rz (0,0,1) → (0,0,1); root R: Ry → (1,0,0), Rx → (1,0,0): end (3,2,3).
    // Order matters here: as ZYX the same numbers would give Rz(90)... on the root instead.
    const Character c = ovoid::anim::import_character(
        kTmp.write("xyz.bvh", chain_bvh("XYZ", "1 2 3 90 90 0 0 0 90")));
    require_near(joint_position(c, "Child", 0), {2, 2, 3});
    require_near(joint_position(c, "EndSite_Child", 0), {3, 2, 3});
    // A non-commuting case for the child: X=90 then Y=90 on (0,0,1): Ry → (1,0,0), Rx → (1,0,0);
    // Y then X would give Rx → (0,-1,0), Ry → (0,-1,0). Root identity at the origin.
    const Character d = ovoid::anim::import_character(
        kTmp.write("xyz2.bvh", chain_bvh("XYZ", "0 0 0 0 0 0 90 90 0")));
    require_near(joint_position(d, "EndSite_Child", 0), {1, 0, 1});
  }
}

TEST_CASE("BVH with CRLF line endings and mixed rotation orders loads like its LF twin",
          "[anim][bvh]") {
  const std::string lf =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
      "Yrotation Xrotation\n"
      " JOINT Arm\n {\n  OFFSET 1 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "  End Site\n  {\n   OFFSET 0 -1 0\n  }\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n"
      "0 0 0 0 0 0 0 0 0\n0 0 0 30 40 50 60 70 80\n";
  std::string crlf;
  for (char ch : lf) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  const Character a = ovoid::anim::import_character(kTmp.write("lf.bvh", lf));
  const Character b = ovoid::anim::import_character(kTmp.write("crlf.bvh", crlf));
  REQUIRE(a.skeleton.size() == b.skeleton.size());
  require_near(joint_position(b, "EndSite_Arm", 0.1), joint_position(a, "EndSite_Arm", 0.1));
  // Hand-computed: the root's R = Rz(30) Ry(40) Rx(50) applied to the arm's world offset, and
  // the arm's own R = Rz(60) Rx(70) Ry(80) on (0, -1, 0).
  const double d = M_PI / 180;
  const Eigen::Matrix3d root = (Eigen::AngleAxisd(30 * d, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(40 * d, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(50 * d, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  const Eigen::Matrix3d arm = (Eigen::AngleAxisd(60 * d, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(70 * d, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(80 * d, Eigen::Vector3d::UnitY()))
                                  .toRotationMatrix();
  const Eigen::Vector3d want = root * (Eigen::Vector3d(1, 0, 0) + arm * Eigen::Vector3d(0, -1, 0));
  CAPTURE(want.transpose());
  require_near(joint_position(a, "EndSite_Arm", 0.1), want);
  REQUIRE(a.clips.at(0).fps == Approx(10.0));
  REQUIRE(a.clips.at(0).frame_count() == 2);
}

TEST_CASE("a BVH header frame count that disagrees with the rows is a warning", "[anim][bvh]") {
  std::string text = chain_bvh("ZXY", "0 0 0 0 0 0 0 0 0", 3);
  text += "0 0 0 0 0 0 0 0 0\n";  // a fourth row under "Frames: 3"
  const Character c = ovoid::anim::import_character(kTmp.write("extra_row.bvh", text));
  REQUIRE(c.clips.at(0).warnings.size() == 1);
  CHECK_THAT(c.clips.at(0).warnings[0],
             Catch::Matchers::Contains("Frames: 3") && Catch::Matchers::Contains("4 motion rows"));
  const Character clean = ovoid::anim::import_character(
      kTmp.write("clean.bvh", chain_bvh("ZXY", "0 0 0 0 0 0 0 0 0", 3)));
  CHECK(clean.clips.at(0).warnings.empty());
}

TEST_CASE("sampling between frames interpolates positions linearly and rotations by slerp",
          "[anim][clip]") {
  // Frame 0: root at x = 0, child rotation Z = 0; frame 1 (t = 0.5 s): x = 2, Z = 90.
  std::string text = chain_bvh("ZXY", "0 0 0 0 0 0 0 0 0", 2);
  text.replace(text.rfind("0 0 0 0 0 0 0 0 0"), 17, "2 0 0 0 0 0 90 0 0");
  const Character c = ovoid::anim::import_character(kTmp.write("interp.bvh", text));
  // At t = 0.25 s: root x = 1; child rotated 45° about z (slerp at half way), its end site (0,0,1)
  // unchanged by a z rotation: end at (1, 0, 2). Use an x offset to see the rotation: the child
  // joint itself sits at (1, 0, 1).
  require_near(joint_position(c, "Child", 0.25), {1, 0, 1});
  const ovoid::anim::Pose pose = ovoid::anim::sample(c.skeleton, c.clips[0], 0.25);
  const Eigen::Quaterniond want(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  CHECK(pose[*c.skeleton.find_joint("Child")].rotation.angularDistance(want) < kPositionTolerance);
  // Clamped outside the keyed range.
  require_near(joint_position(c, "Child", 7.0), {2, 0, 1});
}

TEST_CASE("import errors name the file", "[anim][bvh]") {
  CHECK_THROWS_WITH(ovoid::anim::import_character("/nonexistent/clip.bvh"),
                    Catch::Matchers::Contains("/nonexistent/clip.bvh"));
  const std::string garbage = kTmp.write("garbage.bvh", "this is not a motion file\n");
  CHECK_THROWS_AS(ovoid::anim::import_character(garbage), ovoid::InputError);
}

TEST_CASE("parents come before their children in the flattened skeleton", "[anim][skeleton]") {
  const Character c =
      ovoid::anim::import_character(kTmp.write("order.bvh", chain_bvh("ZYX", "0 0 0 0 0 0 0 0 0")));
  for (int j = 0; j < c.skeleton.size(); ++j) CHECK(c.skeleton.joints[j].parent < j);
  CHECK(c.is_bone[*c.skeleton.find_joint("Root")]);
  CHECK(c.is_end_site[*c.skeleton.find_joint("EndSite_Child")]);
  CHECK_FALSE(c.is_bone[*c.skeleton.find_joint("EndSite_Child")]);
}

// Regression (issue 11, defect 3): frames_at was floor(duration × rate + 1e-6) + 1, and a
// duration that single precision leaves a few ulps short of n / rate dropped the last key
// (robot_expressive's Dance: 3.3333333f s at 24 fps is 79.999998 frames, so 80 frames, not 81).
TEST_CASE("the last key is a frame when single precision leaves its time a little short",
          "[anim][clip]") {
  ovoid::anim::Clip clip;
  SECTION("80 frame intervals at 24 fps, the duration in single precision") {
    clip.duration = static_cast<float>(80.0 / 24.0);
    CHECK(clip.frame_count(24) == 81);
  }
  SECTION("the same far from time zero") {
    clip.start = static_cast<float>(1000.0);
    clip.duration = static_cast<float>(1000.0 + 80.0 / 24.0) - clip.start;
    CHECK(clip.frame_count(24) == 81);
  }
  SECTION("a duration between frames keeps the frames that start before its end") {
    clip.duration = 0.99;  // 29.7 frame intervals at 30 fps
    CHECK(clip.frame_count(30) == 30);
    clip.duration = 1.0;
    CHECK(clip.frame_count(30) == 31);
  }
}

// Regression (issue 11): the JSON fps of a BVH with "Frame Time: 0.0333333" was 29.999998
// (assimp's 1 / float(T)). The frame time is 1/30 to the seven decimals written, so the rate is
// 30 and frame k is at k / 30 s; a frame time that no whole rate rounds to keeps 1 / T.
TEST_CASE("a BVH frame time reads as the whole rate its digits round", "[anim][bvh]") {
  const auto with_time = [](const std::string& time) {
    std::string text = chain_bvh("ZXY", "0 0 0 0 0 0 0 0 0", 3);
    text.replace(text.find("Frame Time: 0.5"), 15, "Frame Time: " + time);
    return text;
  };
  const Character thirty =
      ovoid::anim::import_character(kTmp.write("thirty.bvh", with_time("0.0333333")));
  CHECK(thirty.clips.at(0).fps == 30.0);
  CHECK(thirty.clips.at(0).frame_count() == 3);
  const std::vector<double>& times =
      thirty.clips.at(0).tracks.at(*thirty.skeleton.find_joint("Root")).rotation.times;
  REQUIRE(times.size() == 3);
  CHECK(times[2] == 2.0 / 30.0);
  CHECK(ovoid::anim::frame_rate_of("0.0083333", 0.0083333) == 120.0);
  CHECK(ovoid::anim::frame_rate_of(".041667", .041667) == 24.0);
  CHECK(ovoid::anim::frame_rate_of("3.33333e-2", 3.33333e-2) == 30.0);
  CHECK(ovoid::anim::frame_rate_of("0.0333667", 0.0333667) == 1 / 0.0333667);
  CHECK(ovoid::anim::frame_rate_of("0.5", 0.5) == 2.0);
}
