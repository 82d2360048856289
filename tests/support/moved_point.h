// How far the points of an ellipsoid move between two poses: the probe of the motion-bound tests
// (tests/anim/sweep_test.cpp, tests/anim/sweep_data_test.cpp), which hold it against the bound
// V dt of motion_bound.h.
#pragma once

#include <Eigen/Core>

#include "core/ellipsoid.h"

namespace ovoid::test {

/// |b - a| for the point of ellipsoid `p` and its image in `q`: the centre (axis -1) or the tip of
/// scaled axis `axis` (0, 1 or 2).
inline double moved_point(const Ellipsoid& p, const Ellipsoid& q, int axis) {
  const Eigen::Vector3d a =
      axis < 0 ? p.center() : Eigen::Vector3d(p.center() + p.scaled_axes().col(axis));
  const Eigen::Vector3d b =
      axis < 0 ? q.center() : Eigen::Vector3d(q.center() + q.scaled_axes().col(axis));
  return (b - a).norm();
}

}  // namespace ovoid::test
