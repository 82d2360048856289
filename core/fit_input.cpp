#include "core/fit_input.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <sstream>

#include "core/error.h"
#include "core/tolerances.h"

namespace ovoid {

void validate_fit_points(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) {
    throw InputError("fit: points: need at least 4 points spanning three dimensions (got " +
                     std::to_string(points.size()) + ")");
  }
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      std::ostringstream s;
      s << "fit: point " << i << ": coordinate is not finite (got " << points[i].transpose() << ")";
      throw InputError(s.str());
    }
  }
  // Far from the origin against their size, the points are not what the fits can work with: the
  // convex hull (qhull) and the MVEE iterate on the coordinates, whose double rounding, up to
  // |x| 2^-53, must stay small against the spread of the points (a unit tetrahedron at x = 1e15
  // is rounded by 0.06 at every step: qhull found it flat; issue 17).
  Eigen::Vector3d low = points.front(), high = low;
  double far = 0;
  for (const Eigen::Vector3d& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
    far = std::max(far, p.cwiseAbs().maxCoeff());
  }
  const double size = (high - low).maxCoeff();  // the box's largest side (no overflow)
  if (far > kFitMaxCoordinate || size < kFitMinSize) {
    std::ostringstream s;
    s << "fit: points: they lie up to " << far << " from the origin in a cloud " << size
      << " across: the fits square the coordinates and report volumes in cubed units, which "
         "overflow or underflow outside "
      << kFitMinSize << " to " << kFitMaxCoordinate << "; rescale the mesh (other units)";
    throw InputError(s.str());
  }
  if (far * 0x1p-53 > kFitMaxOffsetRounding * size) {
    std::ostringstream s;
    s << "fit: points: they lie up to " << far << " from the origin in a cloud " << size
      << " across: double precision rounds them by up to " << far * 0x1p-53 << ", more than "
      << kFitMaxOffsetRounding
      << " of their size, and the fits would not hold them; move them nearer the origin";
    throw InputError(s.str());
  }
  // Flatness from the covariance about the mean, accumulated in one pass about the first point
  // (so that a large common offset costs no precision).
  const Eigen::Vector3d origin = points.front();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - origin;
    sum += d;
    second.noalias() += d * d.transpose();
  }
  const double n = static_cast<double>(points.size());
  const Eigen::Matrix3d covariance = second / n - (sum / n) * (sum / n).transpose();
  const Eigen::Vector3d eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance, Eigen::EigenvaluesOnly)
          .eigenvalues();
  if (!(eigenvalues(0) > kFitFlatness * eigenvalues(2))) {
    std::ostringstream s;
    s << "fit: points: the " << points.size()
      << " points are coplanar or collinear (covariance eigenvalues " << eigenvalues.transpose()
      << "); no method fits a solid ellipsoid to flat input";
    throw InputError(s.str());
  }
}

void validate_fit_mesh(const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Triangle>& triangles) {
  validate_fit_points(points);
  const long n = static_cast<long>(points.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (triangles[t][k] < 0 || triangles[t][k] >= n) {
        throw InputError("fit: triangle " + std::to_string(t) + ": vertex index " +
                         std::to_string(triangles[t][k]) + " is out of range [0, " +
                         std::to_string(n) + ")");
      }
    }
  }
}

}  // namespace ovoid
