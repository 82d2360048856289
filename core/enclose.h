// ovoid::enclose — grow an ellipsoid about its centre until it holds every point, exactly.
//
// Every fitting method of core/fit.h ends here. Given a centre c, orthonormal axes (the columns
// of a 3x3 matrix, any handedness) and trial semi-axes, enclose
//   1. orders the axes by decreasing semi-axis and makes them right-handed, and converts them to a
//      unit quaternion q with w >= 0 (the Ellipsoid keeps q; its exact rotation is R(q)/|q|^2);
//   2. counts the points outside the trial ellipsoid (level > 1 in double): "outside before grow";
//   3. scales the three semi-axes by sqrt(max level) when that exceeds 1 (the thesis's "resize the
//      generic ellipsoid to include these exterior vertices", ch. 3), so the shape is kept;
//   4. inflates them by the relative margin max(kFitEnclosureMargin, 512 u r_max/r_min) and checks
//      every point again in double against a bound on the rounding error of the level (derived in
//      enclose.cpp): a point that passes is inside the ellipsoid by its exact definition
//      (core/ellipsoid.h). A point that does not pass triggers one more inflation
//      (kFitGrowMaxPasses).
// Frame and units: those of the points. Cost: two or three passes over the points.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/ellipsoid.h"

namespace ovoid {

struct Enclosure {
  Ellipsoid ellipsoid;
  /// Points with level > 1 (in double) against the trial ellipsoid, before step 3.
  int outside_before_grow = 0;
  /// sqrt(max level) of step 3 (1 when the trial ellipsoid already held every point).
  double grow_factor = 1;
  /// The total relative inflation of step 4 (product over its passes, minus 1).
  double margin = 0;
  /// True when the final check passed: every point is inside by the exact definition. False only
  /// if kFitGrowMaxPasses inflations did not suffice, which the error bound rules out.
  bool verified = false;
};

/// Preconditions: points non-empty and finite; c finite; axes orthonormal to rounding; trial
/// semi-axes finite and > 0 (throws InputError, from the Ellipsoid constructor, otherwise); the
/// rounding bound, hence `verified`, needs r_max / r_min below about 10^13 (flat input, which
/// would exceed it, is rejected before any fit by validate_fit_points).
Enclosure enclose(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& center,
                  const Eigen::Matrix3d& axes, const Eigen::Vector3d& radii);

/// The bound on the relative rounding error of Ellipsoid::level for points inside or near the
/// ellipsoid: 256 u r_max / r_min (u = 2^-53); see enclose.cpp.
double level_error_bound(const Ellipsoid& e);

}  // namespace ovoid
