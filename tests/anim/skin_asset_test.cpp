// The shipped skinned character (assets/skinned/demo_reach.glb, made by
// assets/skinned/make_demo_reach.cpp): ovoid's reader sees what the generator wrote, and `ovoid
// check`'s report on it is the skin's — every pair-frame equal to the independent brute force
// (testkit/skin_brute_force.h) and to the generator's closed form, the other frames clean.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <tuple>

#include "anim/check.h"
#include "anim/rig.h"
#include "anim/scene.h"
#include "anim/skin.h"
#include "anim/skin_check.h"
#include "testkit/skin_brute_force.h"
#include "tests/support/shared_data.h"

namespace {

const std::string kReach = std::string(OVOID_SOURCE_DIR) + "/assets/skinned/demo_reach.glb";
const std::string kExpected =
    std::string(OVOID_SOURCE_DIR) + "/assets/skinned/demo_reach_expected.json";

using PairFrame = std::tuple<int, std::string, std::string>;

/// The generator's closed-form pair-frames (demo_reach_expected.json).
std::set<PairFrame> expected_pair_frames() {
  std::ifstream in(kExpected);
  REQUIRE(in);
  const nlohmann::json doc = nlohmann::json::parse(in);
  std::set<PairFrame> out;
  for (const nlohmann::json& p : doc.at("clips").at("demo_reach")) {
    for (const nlohmann::json& interval : p.at("intervals"))
      for (int k = interval[0].get<int>(); k <= interval[1].get<int>(); ++k)
        out.insert({k, p.at("a").get<std::string>(), p.at("b").get<std::string>()});
  }
  return out;
}

}  // namespace

TEST_CASE("the shipped skinned character reads as its generator wrote it", "[anim][skin][demo]") {
  const ovoid::anim::Character character = ovoid::anim::import_character(kReach);
  REQUIRE(character.clips.size() == 1);
  CHECK(character.clips[0].name == "reach");
  CHECK(character.clips[0].fps == 30.0);
  CHECK(character.clips[0].frame_count() == 61);
  const ovoid::anim::Skin skin = ovoid::anim::import_skin(kReach, character);
  CHECK(skin.warnings.empty());
  CHECK(skin.vertex_count() == 1206);  // three closed capsules, no seam to weld
  CHECK(skin.triangles.size() == 2400);
  std::set<std::string> regions;
  for (const ovoid::anim::SkinRegion& r : skin.regions)
    regions.insert(character.skeleton.joints[r.joint].name);
  CHECK(regions == std::set<std::string>{"Chest", "Hips", "LeftForeArm", "LeftUpperArm",
                                         "RightForeArm", "RightUpperArm"});
  // Smooth weights: the torso's and each elbow's blend zones carry two influences.
  int blended = 0;
  for (int v = 0; v < skin.vertex_count(); ++v)
    blended += skin.influence_begin[v + 1] - skin.influence_begin[v] == 2;
  CHECK(blended > 100);
  // The bind pose is clean: no pair skipped for crossing at rest, only the skeleton's and the
  // blend zones' neighbours.
  const ovoid::anim::Rig rig = ovoid::anim::build_rig(character, ovoid::anim::RigKind::Auto);
  const ovoid::anim::SkinChecker checker = ovoid::anim::prepare_skin_checker(
      character, rig, ovoid::anim::import_skin(kReach, character));
  for (const ovoid::anim::SkinSkippedPair& p : checker.skipped) {
    CAPTURE(p.a, p.b);
    CHECK(p.reason != "intersecting in the rest pose");
  }
}

TEST_CASE(
    "ovoid check on the shipped skinned character: its pair-frames are the brute force's and "
    "the closed form's, its other frames clean",
    "[anim][skin][demo]") {
  const ovoid::anim::Scene scene = ovoid::anim::scenes_from_clip(kReach, "").front();
  const ovoid::anim::CheckResult r = ovoid::anim::check_scene(scene, {});
  REQUIRE(r.frames == 61);
  std::set<PairFrame> reported;
  for (const auto* list : {&r.collisions, &r.contacts}) {
    for (const ovoid::anim::PairSummary& p : *list) {
      CHECK(p.skin);
      for (const auto& [first, last] : p.intervals)
        for (int k = first; k <= last; ++k) reported.insert({k, r.names[p.a], r.names[p.b]});
    }
  }
  // The brute force: every checked region pair, every triangle pair, its own exact test, on the
  // skin deformed at every frame.
  const ovoid::anim::Character& character = scene.characters.front().character;
  ovoid::anim::SkinChecker checker = ovoid::anim::prepare_skin_checker(
      character, scene.characters.front().rig, ovoid::anim::import_skin(kReach, character));
  const ovoid::test::BruteForceSkin pairs = ovoid::test::brute_force_pairs(character, checker.skin);
  CHECK(pairs.checked == checker.pairs);
  const ovoid::anim::Clip& clip = scene.characters.front().clip_data;
  std::set<PairFrame> brute;
  std::set<int> clean;
  for (int k = 0; k < r.frames; k += ovoid::test::kSanitizerStride) {
    const double t = clip.start + k / clip.fps;
    ovoid::anim::check_skin_frame(
        checker,
        ovoid::anim::forward_kinematics(character.skeleton,
                                        ovoid::anim::sample(character.skeleton, clip, t)),
        false);
    const auto hits = ovoid::test::brute_force_hits(checker.skin, checker.positions, pairs.checked);
    if (hits.empty()) clean.insert(k);
    for (const auto& [a, b] : hits) {
      const auto& joints = character.skeleton.joints;
      const std::string x = joints[checker.skin.regions[a].joint].name,
                        y = joints[checker.skin.regions[b].joint].name;
      brute.insert({k, std::min(x, y), std::max(x, y)});
    }
  }
  std::set<PairFrame> expected = expected_pair_frames(), sampled;
  for (const PairFrame& p : reported)
    if (std::get<0>(p) % ovoid::test::kSanitizerStride == 0) sampled.insert(p);
  CHECK(sampled == brute);
  if (ovoid::test::kSanitizerStride == 1) CHECK(reported == expected);
  // A crossing and a clean stretch, both real: 13 colliding frames and at least 40 clean ones.
  CHECK(expected.size() == 13);
  for (const PairFrame& p : expected) CHECK(clean.count(std::get<0>(p)) == 0);
  CHECK(clean.size() * ovoid::test::kSanitizerStride >= 40);
  // The deepest frame is a collision (deeper than the tolerance), on the skin.
  REQUIRE(r.collisions.size() == 1);
  CHECK(r.names[r.collisions[0].a] == "Chest");
  CHECK(r.names[r.collisions[0].b] == "RightForeArm");
  CHECK(r.collisions[0].max_depth > r.tolerance);
}
