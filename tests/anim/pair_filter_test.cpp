// The pair filter alone: which pairs are never checked, and why, without stepping a clip.
#include "anim/pair_filter.h"

#include <catch2/catch.hpp>
#include <map>

#include "tests/support/scene_builder.h"

namespace {

using namespace ovoid::anim;
using ovoid::test::CharacterBuilder;

using Reasons = std::map<std::pair<std::string, std::string>, std::string>;

Reasons reasons_of(const Scene& scene) {
  const PairFilter filter = scene_pair_filter(scene);
  const std::vector<std::string> names = scene_ellipsoid_names(scene);
  Reasons out;
  for (const SkippedPair& s : filter.skipped()) {
    REQUIRE(names[s.a] < names[s.b]);
    out[{names[s.a], names[s.b]}] = s.reason;
  }
  const long n = static_cast<long>(names.size());
  CHECK(filter.checked_pairs() + static_cast<long>(filter.skipped().size()) == n * (n - 1) / 2);
  return out;
}

/// A chain Hips → Spine → Neck (no ellipsoid) → Head, and Hips → Leg, with a far-off Hand on the
/// spine; Spine carries two ellipsoids. Animated (one rotation key track) unless `still`.
SceneCharacter body(const std::string& name, bool still) {
  CharacterBuilder b(name);
  const int hips = b.joint("Hips", -1, {0, 0, 0});
  const int spine = b.joint("Spine", hips, {0, 1, 0});
  const int neck = b.joint("Neck", spine, {0, 2, 0});
  const int head = b.joint("Head", neck, {0, 1, 0});
  const int leg = b.joint("Leg", hips, {0.5, 0, 0});
  const int hand = b.joint("Hand", spine, {5, 0, 0});
  b.ellipsoid("Hips", hips, {0, 0, 0}, {0.6, 0.4, 0.4})
      .ellipsoid("Spine", spine, {0, 1, 0}, {0.5, 1, 0.4})
      .ellipsoid("Spine#1", spine, {0, 0.5, 0}, {0.3, 0.3, 0.3})
      .ellipsoid("Head", head, {0, 0.3, 0}, {0.3, 0.3, 0.3})
      .ellipsoid("Leg", leg, {0, -1, 0}, {0.2, 1, 0.2})
      .ellipsoid("Hand", hand, {0, 0, 0}, {0.2, 0.2, 0.2});
  if (!still) b.rotate_z(hand, 3, 30.0, [](int k) { return 0.1 * k; });
  return b.build();
}

}  // namespace

TEST_CASE("the pair filter skips same-bone, parent-child and rest-pose pairs with their reason",
          "[anim][pair_filter]") {
  const Reasons r = reasons_of(ovoid::test::scene_of({body("x", false)}));
  CHECK(r.at({"Spine", "Spine#1"}) == "same bone");
  CHECK(r.at({"Hips", "Spine"}) == "parent-child");
  CHECK(r.at({"Hips", "Spine#1"}) == "parent-child");
  CHECK(r.at({"Hips", "Leg"}) == "parent-child");
  // Neck carries no ellipsoid: Head's nearest carrying ancestor is Spine.
  CHECK(r.at({"Head", "Spine"}) == "parent-child");
  CHECK(r.at({"Head", "Spine#1"}) == "parent-child");
  // Hand is far from Spine, but its child.
  CHECK(r.at({"Hand", "Spine"}) == "parent-child");
  // Apart in the rest pose and not adjacent: checked. (World: Leg x 0.3..0.7, y -2..0; Spine#1 a
  // ball of radius 0.3 at y 1.5; Head a ball at y 4.3; Hand at x 5.)
  CHECK(r.count({"Leg", "Spine#1"}) == 0);
  CHECK(r.count({"Hand", "Hips"}) == 0);
  CHECK(r.count({"Head", "Hips"}) == 0);
  CHECK(r.size() == 8);
}

TEST_CASE("a pair overlapping in the rest pose is skipped, a touching-free one is checked",
          "[anim][pair_filter]") {
  CharacterBuilder b("c");
  const int root = b.joint("Root", -1, {0, 0, 0});
  const int left = b.joint("Left", root, {-1, 0, 0});
  const int right = b.joint("Right", root, {1, 0, 0});
  const int far = b.joint("Far", root, {10, 0, 0});
  b.ellipsoid("Left", left, {0, 0, 0}, {1.2, 0.5, 0.5})       // x -2.2 .. 0.2
      .ellipsoid("Right", right, {0, 0, 0}, {1.1, 0.5, 0.5})  // x -0.1 .. 2.1: overlaps Left
      .ellipsoid("Far", far, {0, 0, 0}, {1, 1, 1})
      .rotate_z(far, 2, 30.0, [](int k) { return 0.5 * k; });
  const Reasons r = reasons_of(ovoid::test::scene_of({b.build()}));
  CHECK(r.at({"Left", "Right"}) == "overlapping in the rest pose");
  CHECK(r.count({"Far", "Right"}) == 0);
  CHECK(r.count({"Far", "Left"}) == 0);
}

TEST_CASE("a static character is checked as it stands: only same-bone pairs are skipped",
          "[anim][pair_filter]") {
  const Reasons r = reasons_of(ovoid::test::scene_of({body("x", true)}));
  REQUIRE(r.size() == 1);
  CHECK(r.at({"Spine", "Spine#1"}) == "same bone");
}

TEST_CASE("pairs across characters are skipped only by the scene's ignores",
          "[anim][pair_filter]") {
  Scene scene = ovoid::test::scene_of({body("a", false), body("b", false)});
  // Both characters stand on the same spot: every cross pair overlaps in the rest pose.
  scene.ignore.push_back({"a/Hand", "b/Head"});
  scene.ignore.push_back({"a/Hips", "a/Spine"});  // already parent-child: keeps that reason
  const Reasons r = reasons_of(scene);
  CHECK(r.at({"a/Hand", "b/Head"}) == "ignored by the scene");
  CHECK(r.at({"a/Hips", "a/Spine"}) == "parent-child");
  CHECK(r.count({"a/Hips", "b/Hips"}) == 0);
  CHECK(r.count({"a/Spine", "b/Spine"}) == 0);
}
