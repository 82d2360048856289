// Contact against collision: the depth tolerance and its default.
#include "anim/tolerance.h"

#include <catch2/catch.hpp>

#include "anim/check.h"
#include "tests/support/scene_builder.h"

namespace {

using namespace ovoid::anim;
using ovoid::test::CharacterBuilder;

/// Two unit balls on two root joints; the second moves along x so that at frame k the balls
/// interpenetrate by depths[k] (sphere depth: 2 - centre distance, exact).
Scene balls(const std::vector<double>& depths) {
  CharacterBuilder b("balls");
  const int left = b.joint("Left", -1, {0, 0, 0});
  const int right = b.joint("Right", -1, {5, 0, 0});  // apart in the rest pose
  b.ellipsoid("Left", left, {0, 0, 0}, {1, 1, 1}).ellipsoid("Right", right, {0, 0, 0}, {1, 1, 1});
  b.translate(right, static_cast<int>(depths.size()), 10.0,
              [&](int k) { return Eigen::Vector3d(2.0 - depths[k], 0, 0); });
  b.rotate_z(left, static_cast<int>(depths.size()), 10.0, [](int) { return 0.0; });
  return ovoid::test::scene_of({b.build()});
}

std::vector<std::pair<int, int>> intervals(const std::vector<PairSummary>& list) {
  return list.empty() ? std::vector<std::pair<int, int>>{} : list.front().intervals;
}

}  // namespace

TEST_CASE("a penetration just deeper than the tolerance is a collision, just shallower a contact",
          "[anim][tolerance]") {
  const double d = 0.25;
  // Frames: apart, touching, D - 1e-9, D + 1e-9, D - 1e-9, 1.0, apart.
  const Scene scene = balls({-0.5, 0.0, d - 1e-9, d + 1e-9, d - 1e-9, 1.0, -0.5});
  CheckOptions options;
  options.tolerance = d;
  const CheckResult r = check_scene(scene, options);
  CHECK(r.tolerance == d);
  CHECK(intervals(r.collisions) == std::vector<std::pair<int, int>>{{3, 3}, {5, 5}});
  CHECK(intervals(r.contacts) == std::vector<std::pair<int, int>>{{1, 2}, {4, 4}});
  REQUIRE(r.collisions.size() == 1);
  CHECK(r.collisions.front().max_depth == Approx(1.0));
  // Tolerance 0: every penetration is a collision, touching stays a contact.
  options.tolerance = 0.0;
  const CheckResult zero = check_scene(scene, options);
  CHECK(intervals(zero.collisions) == std::vector<std::pair<int, int>>{{2, 5}});
  CHECK(intervals(zero.contacts) == std::vector<std::pair<int, int>>{{1, 1}});
}

TEST_CASE("the default tolerance is 1 cm in known units, else 1/175 of the character's size",
          "[anim][tolerance]") {
  CHECK(*metres_per_unit("cm") == 0.01);
  CHECK(*metres_per_unit("Meters") == 1.0);
  CHECK(*metres_per_unit("in") == 0.0254);
  CHECK_FALSE(metres_per_unit("").has_value());
  CHECK_FALSE(metres_per_unit("furlong").has_value());
  Scene scene = balls({0.1, 0.2});
  scene.units = "mm";
  CHECK(default_tolerance(scene).depth == Approx(10.0));
  scene.units = "m";
  CHECK(default_tolerance(scene).depth == Approx(0.01));
  // Unknown units: a character whose joints span 175 units (a 1.75 m body in cm) gets 1 unit.
  scene.units = "";
  CharacterBuilder b("tall");
  const int root = b.joint("Root", -1, {0, 0, 0});
  b.joint("Top", root, {0, 175, 0});
  b.ellipsoid("Root", root, {0, 0, 0}, {1, 1, 1});
  Scene tall = ovoid::test::scene_of({b.build()});
  CHECK(default_tolerance(tall).depth == Approx(1.0));
  tall.characters.front().scale = 2.0;  // placed twice as large
  CHECK(default_tolerance(tall).depth == Approx(2.0));
  CHECK_THAT(default_tolerance(tall).origin, Catch::Matchers::Contains("units unknown"));
}
