#include "core/prefilter.h"

#include <cmath>

namespace ovoid {
namespace {

constexpr double u = kUnitRoundoff;

double squared_distance(const Ellipsoid& a, const Ellipsoid& b) {
  const double dx = a.center()(0) - b.center()(0);
  const double dy = a.center()(1) - b.center()(1);
  const double dz = a.center()(2) - b.center()(2);
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

// Rounding: each difference is within u|d̂| of exact, so the computed squared distance is within
// a factor (1 ± 6u) of exact (three products and two sums on top); the squared radius sum within
// (1 ± 3u). Requiring a relative margin of 16u on each side therefore certifies the comparison.
bool enclosing_spheres_separated(const Ellipsoid& a, const Ellipsoid& b) {
  const double reach = a.max_radius() + b.max_radius();
  return squared_distance(a, b) * (1 - 16 * u) > reach * reach * (1 + 16 * u);
}

bool core_spheres_overlap(const Ellipsoid& a, const Ellipsoid& b) {
  const double reach = a.min_radius() + b.min_radius();
  return squared_distance(a, b) * (1 + 16 * u) < reach * reach * (1 - 16 * u);
}

// The stored half extents bound the exact extents from above (ellipsoid.cpp); the difference of
// centres is within u|d̂| of exact and the sum of extents within u of its value.
bool boxes_separated(const Ellipsoid& a, const Ellipsoid& b) {
  for (int i = 0; i < 3; ++i) {
    const double gap = std::fabs(a.center()(i) - b.center()(i));
    const double reach = a.box_half_extents()(i) + b.box_half_extents()(i);
    if (gap * (1 - 4 * u) > reach * (1 + 4 * u)) return true;
  }
  return false;
}

namespace {

Relation compare(double distance2, double reach) {
  const double reach2 = reach * reach;
  if (distance2 > reach2) return Relation::Separated;
  if (distance2 == reach2) return Relation::Touching;
  return Relation::Overlapping;
}

}  // namespace

Relation enclosing_sphere_relation(const Ellipsoid& a, const Ellipsoid& b) {
  return compare(squared_distance(a, b), a.max_radius() + b.max_radius());
}

Relation core_sphere_relation(const Ellipsoid& a, const Ellipsoid& b) {
  return compare(squared_distance(a, b), a.min_radius() + b.min_radius());
}

Relation box_relation(const Ellipsoid& a, const Ellipsoid& b) {
  bool touching = false;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::fabs(a.center()(i) - b.center()(i));
    const double reach = a.box_half_extents()(i) + b.box_half_extents()(i);
    if (gap > reach) return Relation::Separated;
    if (gap == reach) touching = true;
  }
  return touching ? Relation::Touching : Relation::Overlapping;
}

}  // namespace ovoid
