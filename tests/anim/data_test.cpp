// Every shared clip and character loads and checks without error; the summaries go to the log.
#include <algorithm>
#include <catch2/catch.hpp>
#include <iostream>

#include "anim/check.h"
#include "anim/import.h"
#include "anim/report.h"
#include "anim/rig.h"
#include "anim/scene.h"
#include "tests/support/shared_data.h"

TEST_CASE("the shared clips and characters load and check", "[anim][data]") {
  const std::string name = GENERATE(
      as<std::string>{}, "cmu_01_01_forward_jumps.bvh", "cmu_131_01_mj_start_walk_stop.bvh",
      "cmu_131_02_mj_start_walk_stop.bvh", "boxing_toes.bvh", "cmu_60_10_salsa_lead_scaled.bvh",
      "cmu_61_10_salsa_follow_scaled.bvh", "cesium_man.glb", "robot_expressive.glb",
      "bcn_epileptic.x", "motion_capture_rom.ase");
  CAPTURE(name);
  const std::string path = ovoid::test::shared_data(name);
  const ovoid::anim::Scene scene = ovoid::anim::scene_from_clip(path);
  REQUIRE(!scene.characters[0].rig.ellipsoids.empty());
  ovoid::anim::CheckOptions options;
  // Keep the test fast: the first 400 frames (the benchmarks run whole clips); under the
  // sanitizers the first 1 / kSanitizerStride of those (67 of a long clip, 8 of Cesium Man's 48),
  // which run the same import, rig, frame loop, sweep and skin stage on every clip (the skinned
  // ones cost ~0.7 s a frame there).
  options.last_frame = std::min(399, scene.characters[0].clip_data.frame_count() - 1) /
                       ovoid::test::kSanitizerStride;
  const ovoid::anim::CheckResult r = ovoid::anim::check_scene(scene, options);
  CHECK(r.frames == options.last_frame + 1);
  CHECK(r.pairs_considered > 0);
  std::cout << ovoid::anim::report_text(r, name, 0.0).substr(0, 2000) << "\n";
}

TEST_CASE("every segment ellipsoid of the shared clips holds its bone's two ends",
          "[anim][rig][data]") {
  // Premise: the long semi-axis is half the segment plus a margin, centred on the segment's
  // midpoint along it, so both ends (the joint and 2 × centre) lie strictly inside (level < 1) in
  // the rest pose; for ends spread around a joint the centre is their centroid with the joint, and
  // the axis reaches every end's projection, which keeps the joint and 2 × centre inside too.
  const std::string name =
      GENERATE(as<std::string>{}, "cmu_131_01_mj_start_walk_stop.bvh", "boxing_toes.bvh",
               "cmu_60_10_salsa_lead_scaled.bvh", "motion_capture_rom.ase");
  CAPTURE(name);
  const ovoid::anim::Character c = ovoid::anim::import_character(ovoid::test::shared_data(name));
  const std::vector<Eigen::Affine3d> world =
      ovoid::anim::forward_kinematics(c.skeleton, ovoid::anim::rest_pose(c.skeleton));
  int checked = 0;
  for (const ovoid::anim::RigEllipsoid& e : ovoid::anim::build_segment_rig(c).ellipsoids) {
    const ovoid::Ellipsoid placed = ovoid::anim::world_ellipsoid(world[e.joint], e);
    CAPTURE(e.name);
    CHECK(placed.level(world[e.joint].translation()) < 1.0);
    const Eigen::Vector3d far_end = world[e.joint] * (2.0 * e.center);
    CHECK(placed.level(far_end) < 1.0);
    ++checked;
  }
  CHECK(checked >= 18);
}

TEST_CASE("per-bone fits of skins and rigid meshes hold their vertices", "[anim][rig][data]") {
  // Premise: each fitted ellipsoid is ovoid::fit's minimum-volume ellipsoid of the bone's
  // vertices (dominant weight >= the threshold), in the bone's frame, and holds every one of
  // them exactly; the level of each vertex is then <= 1 up to the rounding of level() itself.
  const std::string name =
      GENERATE(as<std::string>{}, "cesium_man.glb", "robot_expressive.glb", "bcn_epileptic.x",
               "motion_capture_rom.ase", "jeep_psionic.3ds");
  CAPTURE(name);
  const ovoid::anim::Character c = ovoid::anim::import_character(ovoid::test::shared_data(name));
  REQUIRE(!c.skin.empty());
  const ovoid::anim::Rig rig = ovoid::anim::build_fitted_rig(c);
  REQUIRE(rig.ellipsoids.size() >= 7);
  long vertices = 0;
  for (const ovoid::anim::RigEllipsoid& e : rig.ellipsoids) {
    const ovoid::Ellipsoid placed(e.center, e.rotation, e.radii);
    double worst = 0;
    for (const ovoid::anim::SkinVertex& v : c.skin) {
      if (v.joint != e.joint || v.weight < ovoid::anim::kDefaultSkinWeightThreshold) continue;
      worst = std::max(worst, placed.level(v.position));
      ++vertices;
    }
    CAPTURE(e.name, worst);
    CHECK(worst <= 1.0 + 1e-9);
  }
  std::cout << name << ": " << rig.ellipsoids.size() << " fitted ellipsoids over " << vertices
            << " vertices\n";
}

TEST_CASE("a static multi-object file is checked as a one-frame scene of its objects",
          "[anim][data]") {
  const ovoid::anim::Scene scene =
      ovoid::anim::scene_from_clip(ovoid::test::shared_data("jeep_psionic.3ds"));
  REQUIRE(scene.characters[0].rig.ellipsoids.size() == 7);  // body and wheels
  const ovoid::anim::CheckResult r = ovoid::anim::check_scene(scene, {});
  CHECK(r.frames == 1);
  CHECK(r.skipped.empty());  // no rest pose to excuse overlaps in a static file
  CHECK(r.pairs_considered == 21);
  std::cout << ovoid::anim::report_text(r, "jeep_psionic.3ds", 0.0);
}

// Regression (issue 11, defect 3): 81 keys over 3.333 s at 24 fps were checked as 80 frames.
TEST_CASE("robot_expressive's Dance is checked with all of its 81 keys", "[anim][clip][data]") {
  const ovoid::anim::Character robot =
      ovoid::anim::import_character(ovoid::test::shared_data("robot_expressive.glb"));
  const ovoid::anim::Clip dance = ovoid::anim::select_clip(robot, "Dance");
  size_t keys = 0;
  for (const ovoid::anim::JointTrack& t : dance.tracks)
    keys = std::max({keys, t.translation.times.size(), t.rotation.times.size()});
  CAPTURE(dance.duration, dance.fps);
  CHECK(keys == 81);
  CHECK(dance.frame_count() == 81);
}
