// Validation of the input of the bounding-ellipsoid fits (core/fit.h, core/mvee.h, core/hull.h).
//
// Every fit needs at least four finite points that span three dimensions. Flat input (coplanar or
// collinear points, or all points equal) has no enclosing ellipsoid of positive volume that any
// of the methods could find stably, and is rejected rather than answered with a needle or a disc:
// the covariance of the points must have λ_min > kFitFlatness · λ_max (core/tolerances.h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/hull.h"

namespace ovoid {

/// Throws InputError naming the first problem: fewer than 4 points, a non-finite coordinate
/// ("point K: coordinate is not finite"), or flat input ("points are coplanar or collinear").
void validate_fit_points(const std::vector<Eigen::Vector3d>& points);

/// validate_fit_points, and every triangle index in [0, points.size()).
void validate_fit_mesh(const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Triangle>& triangles);

}  // namespace ovoid
