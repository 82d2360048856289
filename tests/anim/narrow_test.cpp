// The narrow stage alone: certified relation, contact, reuse and near misses of one pair.
#include "anim/narrow.h"

#include <catch2/catch.hpp>

namespace {

using namespace ovoid;
using namespace ovoid::anim;

std::vector<Ellipsoid> two_spheres(double distance) {
  return {Ellipsoid({0, 0, 0}, Eigen::Quaterniond::Identity(), {1, 1, 1}),
          Ellipsoid({distance, 0, 0}, Eigen::Quaterniond::Identity(), {1, 1, 1})};
}

}  // namespace

TEST_CASE("the narrow stage classifies exactly and gives the contact from a towards b",
          "[anim][narrow]") {
  NarrowPhase narrow(4, 0.0);
  CheckStats stats;
  const std::vector<char> changed{1, 1};
  const PairAnswer overlap = narrow.answer(1, 0, 0, 1, two_spheres(1.5), changed, stats);
  CHECK(overlap.relation == Relation::Overlapping);
  CHECK(overlap.contact.scale == Approx(0.75));
  CHECK(overlap.contact.normal.isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  const PairAnswer touch = narrow.answer(1, 1, 0, 1, two_spheres(2.0), changed, stats);
  CHECK(touch.relation == Relation::Touching);
  CHECK(touch.colliding());
  const PairAnswer apart = narrow.answer(1, 2, 0, 1, two_spheres(2.5), changed, stats);
  CHECK(apart.relation == Relation::Separated);
  CHECK_FALSE(apart.near);
  CHECK(stats.classified == 3);
  CHECK(stats.contacts == 2);
}

TEST_CASE("an answer is reused exactly when neither pose changed since the previous frame",
          "[anim][narrow]") {
  NarrowPhase narrow(4, 0.0);
  CheckStats stats;
  const std::vector<Ellipsoid> world = two_spheres(1.5);
  narrow.answer(1, 0, 0, 1, world, {1, 1}, stats);
  narrow.answer(1, 1, 0, 1, world, {0, 0}, stats);  // frame 1 follows frame 0: reused
  CHECK(stats.reused == 1);
  narrow.answer(1, 2, 0, 1, world, {0, 1}, stats);  // b moved: classified again
  CHECK(stats.reused == 1);
  narrow.answer(1, 4, 0, 1, world, {0, 0}, stats);  // frame 3 was not seen: no reuse
  CHECK(stats.reused == 1);
  CHECK(stats.classified == 3);
}

TEST_CASE("a near miss is a separated pair closer than the clearance (spheres: exactly)",
          "[anim][narrow]") {
  // Unit spheres with a gap g: each grown by D/2 touch iff g <= D.
  const std::vector<char> changed{1, 1};
  for (const auto& [gap, clearance, near] :
       {std::tuple{0.5, 0.6, true}, std::tuple{0.5, 0.4, false}, std::tuple{0.5, 0.5, true}}) {
    CAPTURE(gap, clearance);
    NarrowPhase narrow(4, clearance);
    CheckStats stats;
    const PairAnswer a = narrow.answer(1, 0, 0, 1, two_spheres(2 + gap), changed, stats);
    CHECK(a.relation == Relation::Separated);
    CHECK(a.near == near);
    if (near) CHECK(a.contact.scale > 1.0);
  }
}
