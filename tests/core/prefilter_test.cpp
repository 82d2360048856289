// The pre-tests never contradict the exact oracle; the plain sphere and box tests err only on the
// side their volumes imply.
#include "core/prefilter.h"

#include <catch2/catch.hpp>

#include "tests/core/sets.h"

namespace ovoid {

TEST_CASE("certified pre-tests never contradict the oracle", "[prefilter]") {
  const testkit::PairSet* sets[] = {&test::generic_pairs(), &test::near_tangent_pairs(),
                                    &test::touching_pairs(), &test::containment_pairs(),
                                    &test::extreme_pairs()};
  int decided = 0;
  for (const testkit::PairSet* set : sets) {
    for (const testkit::LabelledPair& p : set->pairs) {
      if (enclosing_spheres_separated(p.a, p.b)) {
        REQUIRE(p.truth == Relation::Separated);
        ++decided;
      }
      if (boxes_separated(p.a, p.b)) {
        REQUIRE(p.truth == Relation::Separated);
        ++decided;
      }
      if (centre_line_separated(p.a, p.b)) {
        REQUIRE(p.truth == Relation::Separated);
        ++decided;
      }
      if (centre_segment_overlap(p.a, p.b)) {
        REQUIRE(p.truth == Relation::Overlapping);
        ++decided;
      }
      if (core_spheres_overlap(p.a, p.b)) {
        REQUIRE(p.truth == Relation::Overlapping);
        ++decided;
      }
    }
  }
  CHECK(decided > 3000);
}

TEST_CASE("enclosing volumes only ever err towards collision, core spheres towards separation",
          "[prefilter]") {
  int false_collide = 0, false_separate = 0;
  for (const testkit::LabelledPair& p : test::generic_pairs().pairs) {
    const bool truly = collides(p.truth);
    if (!collides(enclosing_sphere_relation(p.a, p.b))) REQUIRE_FALSE(truly);
    if (!collides(box_relation(p.a, p.b))) REQUIRE_FALSE(truly);
    if (collides(core_sphere_relation(p.a, p.b))) REQUIRE(truly);
    false_collide += collides(enclosing_sphere_relation(p.a, p.b)) && !truly;
    false_separate += !collides(core_sphere_relation(p.a, p.b)) && truly;
  }
  // Both stand-ins are inaccurate on the thesis's random set (thesis §5.3): the point of measuring.
  CHECK(false_collide > 100);
  CHECK(false_separate > 100);
}

}  // namespace ovoid
