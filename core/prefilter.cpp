#include "core/prefilter.h"

#include <algorithm>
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

// Rounding (derivation): with n̂ = fl(c_B - c_A) within u|n̂| of n, and S's entries within 18u r_j
// (ellipsoid.cpp), each component of the computed S^T n̂ is within 37u r_j |n̂| of the exact
// S^T n̂, so |σ̂ - σ| <= 70u r_max |n̂| + 3u σ̂ including the difference between n̂ and n and the
// norm's own rounding; |n̂|² is within 6u of |n|². The constants below are twice these.
bool centre_line_separated(const Ellipsoid& a, const Ellipsoid& b) {
  const Eigen::Vector3d n = b.center() - a.center();
  const double length2 = n.squaredNorm();
  const double sigma_a = (a.scaled_axes().transpose() * n).norm();
  const double sigma_b = (b.scaled_axes().transpose() * n).norm();
  const double slack = 144 * u * (a.max_radius() + b.max_radius()) * std::sqrt(length2);
  return length2 * (1 - 16 * u) > (sigma_a + sigma_b) * (1 + 8 * u) + slack;
}

// Rounding (derivation): the entries of W = D^-1 R^T are within 20u fl(1/r_i), so each component
// of the computed W n̂ is within 42u w_max |n̂| of the exact W n, and |α̂ - α| <= 75u w_max |n̂| +
// 4u α̂. As α >= w_min |n|, α's relative error is at most δ = 75u (r_max/r_min) + 4u; the test
// below allows twice that on each of α and β.
bool centre_segment_overlap(const Ellipsoid& a, const Ellipsoid& b) {
  const Eigen::Vector3d n = b.center() - a.center();
  const double alpha = (a.inverse_scaled_axes() * n).norm();
  const double beta = (b.inverse_scaled_axes() * n).norm();
  const double aspect = std::max(a.max_radius() / a.min_radius(), b.max_radius() / b.min_radius());
  const double delta = 2 * (75 * u * aspect * (1 + 4 * u) + 4 * u);
  return (alpha + beta) * (1 - delta) * (1 - 4 * u) >
         alpha * beta * (1 + delta) * (1 + delta) * (1 + 4 * u);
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
