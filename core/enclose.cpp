#include "core/enclose.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/tolerances.h"

namespace ovoid {

// The rounding error of a level. Ellipsoid::level computes L^ = fl(|fl(W^ fl(x - c))|^2) with the
// stored W^ = D^-1 R^T, whose entries are within 20 u fl(1/r_i) <= 20 u (1 + u) / r_i of exact
// (core/ellipsoid.h, kInverseScaledAxisError), u = 2^-53. Let d = x - c and y = W d exactly, so
// that L = |y|^2 is the exact level. Then
//   fl(x - c) = d (1 + δ) componentwise, |δ| <= u;
//   |y^_i - y_i| <= (20 u + u + γ3) (1 + O(u)) |d|_1 / r_i   (entry error, subtraction, 3-term dot
//                   product with γ3 = 3u / (1 - 3u); no fused operations: -ffp-contract=off)
//               <= 25 u √3 |d| / r_min <= 44 u A |y|,  A = r_max / r_min,
// since |W_ij| <= 1 / r_i and |d| <= r_max |y| (W is D^-1 times a rotation). Hence
// |y^ - y| <= √3 · 44 u A |y| <= 77 u A |y|, and with the rounding of the sum of squares (γ3),
//   L <= L^ / ((1 - 77 u A)^2 (1 - γ3)) <= L^ (1 + 256 u A)   whenever 77 u A <= 1/8.
// This holds for every point, inside or not.
double level_error_bound(const Ellipsoid& e) {
  return 256 * kUnitRoundoff * (e.max_radius() / e.min_radius());
}

namespace {

struct LevelScan {
  double max_level = 0;
  int outside = 0;  // points with level > 1
};

LevelScan scan_levels(const Ellipsoid& e, const std::vector<Eigen::Vector3d>& points) {
  LevelScan scan;
  for (const Eigen::Vector3d& p : points) {
    const double l = e.level(p);
    scan.max_level = std::max(scan.max_level, l);
    scan.outside += l > 1 ? 1 : 0;
  }
  return scan;
}

Eigen::Quaterniond quaternion_with_positive_w(const Eigen::Matrix3d& rotation) {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

}  // namespace

Enclosure enclose(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& center,
                  const Eigen::Matrix3d& axes, const Eigen::Vector3d& radii) {
  // 1. Axes in decreasing order of semi-axis, right-handed.
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return radii(a) > radii(b); });
  Eigen::Matrix3d sorted_axes;
  Eigen::Vector3d r;
  for (int k = 0; k < 3; ++k) {
    sorted_axes.col(k) = axes.col(order[k]);
    r(k) = radii(order[k]);
  }
  if (sorted_axes.determinant() < 0) sorted_axes.col(2) = -sorted_axes.col(2);
  const Eigen::Quaterniond q = quaternion_with_positive_w(sorted_axes);

  // 2. and 3. Count the points outside the trial ellipsoid and scale it to hold them all.
  Enclosure result{Ellipsoid(center, q, r), 0, 1, 0, false};
  const LevelScan trial = scan_levels(result.ellipsoid, points);
  result.outside_before_grow = trial.outside;
  if (trial.max_level > 1) {
    result.grow_factor = std::sqrt(trial.max_level);
    r *= result.grow_factor;
  }

  // 4. Inflate by the margin and verify against the rounding bound: a point with
  // L^ <= 1 / (1 + bound) has exact level L <= L^ (1 + bound) <= 1.
  const double aspect = r.maxCoeff() / r.minCoeff();
  const double margin = std::max(kFitEnclosureMargin, 512 * kUnitRoundoff * aspect);
  double total = 1;
  for (int pass = 0; pass < kFitGrowMaxPasses; ++pass) {
    r *= 1 + margin;
    total *= 1 + margin;
    result.ellipsoid = Ellipsoid(center, q, r);
    const double bound = level_error_bound(result.ellipsoid);
    if (scan_levels(result.ellipsoid, points).max_level <= 1 / (1 + bound)) {
      result.verified = true;
      break;
    }
  }
  result.margin = total - 1;
  return result;
}

}  // namespace ovoid
