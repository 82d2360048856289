#include "core/fit.h"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>

#include "core/enclose.h"
#include "core/fit_input.h"
#include "core/mvee.h"

namespace ovoid {

namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Weighted first and second moments about a reference point (the first point, so that large
// offsets do not cost precision), turned into a mean and a covariance.
class Moments {
 public:
  explicit Moments(const Eigen::Vector3d& reference) : reference_(reference) {}
  void add(const Eigen::Vector3d& p, double weight) {
    const Eigen::Vector3d d = p - reference_;
    weight_ += weight;
    first_ += weight * d;
    second_.noalias() += weight * d * d.transpose();
  }
  // For a distribution given directly by its weighted moments about the reference.
  void add_moments(double weight, const Eigen::Vector3d& first, const Eigen::Matrix3d& second) {
    weight_ += weight;
    first_ += first;
    second_ += second;
  }
  Eigen::Vector3d mean() const { return reference_ + first_ / weight_; }
  Eigen::Matrix3d covariance() const {
    const Eigen::Vector3d m = first_ / weight_;
    return second_ / weight_ - m * m.transpose();
  }

 private:
  Eigen::Vector3d reference_;
  double weight_ = 0;
  Eigen::Vector3d first_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_ = Eigen::Matrix3d::Zero();
};

// Thesis ch. 3: axes = eigenvectors of the covariance, semi-axes = the largest |projection| of the
// points on each axis about the centre, then grown (enclose) until every point is inside.
FitResult fit_from_moments(FitMethod method, const std::vector<Eigen::Vector3d>& points,
                           const Eigen::Vector3d& center, const Eigen::Matrix3d& covariance,
                           Clock::time_point start, double extra_ms) {
  const Eigen::Matrix3d axes =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors();
  Eigen::Vector3d radii = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points)
    radii = radii.cwiseMax((axes.transpose() * (p - center)).cwiseAbs());
  // Non-flat input (validated) has a positive extent along every axis; guard the constructor
  // anyway.
  radii = radii.cwiseMax(1e-300 + 1e-12 * radii.maxCoeff());
  const Enclosure e = enclose(points, center, axes, radii);
  FitResult r{method, e.ellipsoid};
  r.volume = e.ellipsoid.volume();
  r.outside_before_grow = e.outside_before_grow;
  r.milliseconds = elapsed_ms(start) + extra_ms;
  return r;
}

double triangle_area(const std::vector<Eigen::Vector3d>& points, const Triangle& t) {
  return 0.5 * (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).norm();
}

}  // namespace

const char* to_string(FitMethod m) {
  switch (m) {
    case FitMethod::Covariance:
      return "covariance";
    case FitMethod::CovarianceVertices:
      return "covariance-vertices";
    case FitMethod::Hull:
      return "hull";
    case FitMethod::Weighted:
      return "weighted";
    case FitMethod::HullSurface:
      return "hull-surface";
    case FitMethod::Mvee:
      return "mvee";
  }
  return "unknown";
}

std::optional<FitMethod> parse_fit_method(const std::string& name) {
  for (FitMethod m : kAllFitMethods) {
    if (name == to_string(m)) return m;
  }
  return std::nullopt;
}

FitResult fit_covariance(const std::vector<Eigen::Vector3d>& points,
                         const std::vector<Triangle>& triangles) {
  const Clock::time_point start = Clock::now();
  validate_fit_mesh(points, triangles);
  if (triangles.empty()) {
    FitResult r = fit_covariance_vertices(points);
    r.method = FitMethod::Covariance;
    return r;
  }
  // Σ over corners = Σ over vertices weighted by their corner count (valence): one pass over
  // the triangles counting, one over the vertices accumulating.
  std::vector<int> corners(points.size(), 0);
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) ++corners[t[k]];
  }
  Moments m(points.front());
  for (size_t i = 0; i < points.size(); ++i) {
    if (corners[i] > 0) m.add(points[i], corners[i]);
  }
  return fit_from_moments(FitMethod::Covariance, points, m.mean(), m.covariance(), start, 0);
}

FitResult fit_covariance_vertices(const std::vector<Eigen::Vector3d>& points) {
  const Clock::time_point start = Clock::now();
  validate_fit_points(points);
  Moments m(points.front());
  for (const Eigen::Vector3d& p : points) m.add(p, 1);
  return fit_from_moments(FitMethod::CovarianceVertices, points, m.mean(), m.covariance(), start,
                          0);
}

FitResult fit_hull(const std::vector<Eigen::Vector3d>& points, const ConvexHull& hull) {
  const Clock::time_point start = Clock::now();
  Moments m(points.front());
  for (int i : hull.vertices) m.add(points[i], 1);
  return fit_from_moments(FitMethod::Hull, points, m.mean(), m.covariance(), start,
                          hull.milliseconds);
}

FitResult fit_weighted(const std::vector<Eigen::Vector3d>& points, const ConvexHull& hull) {
  const Clock::time_point start = Clock::now();
  Moments m(points.front());
  for (const Triangle& t : hull.triangles) {
    const double area = triangle_area(points, t);
    for (int k = 0; k < 3; ++k) m.add(points[t[k]], area);
  }
  return fit_from_moments(FitMethod::Weighted, points, m.mean(), m.covariance(), start,
                          hull.milliseconds);
}

// Over a triangle (p, q, r) of area A with uniform density, about the reference o (offsets
// p, q, r below are from o): ∫ x = A m with m = (p + q + r)/3, and
// ∫ x xᵀ = A/12 (9 m mᵀ + p pᵀ + q qᵀ + r rᵀ) (Ericson §4.4, eq. for C_ij).
FitResult fit_hull_surface(const std::vector<Eigen::Vector3d>& points, const ConvexHull& hull) {
  const Clock::time_point start = Clock::now();
  const Eigen::Vector3d o = points.front();
  Moments m(o);
  for (const Triangle& t : hull.triangles) {
    const double area = triangle_area(points, t);
    const Eigen::Vector3d p = points[t[0]] - o, q = points[t[1]] - o, r = points[t[2]] - o;
    const Eigen::Vector3d centroid = (p + q + r) / 3;
    const Eigen::Matrix3d second =
        (area / 12) * (9 * centroid * centroid.transpose() + p * p.transpose() + q * q.transpose() +
                       r * r.transpose());
    m.add_moments(area, area * centroid, second);
  }
  return fit_from_moments(FitMethod::HullSurface, points, m.mean(), m.covariance(), start,
                          hull.milliseconds);
}

FitResult fit_mvee(const std::vector<Eigen::Vector3d>& points) {
  const MveeResult mvee = minimum_volume_ellipsoid(points);
  FitResult r{FitMethod::Mvee, mvee.ellipsoid};
  r.volume = mvee.ellipsoid.volume();
  r.outside_before_grow = mvee.outside_before_grow;
  r.milliseconds = mvee.milliseconds;
  r.iterations = mvee.iterations;
  r.converged = mvee.converged;
  return r;
}

FitResult fit(FitMethod method, const std::vector<Eigen::Vector3d>& points,
              const std::vector<Triangle>& triangles) {
  switch (method) {
    case FitMethod::Covariance:
      return fit_covariance(points, triangles);
    case FitMethod::CovarianceVertices:
      return fit_covariance_vertices(points);
    case FitMethod::Mvee:
      return fit_mvee(points);
    default:
      break;
  }
  validate_fit_mesh(points, triangles);
  const ConvexHull hull = convex_hull(points);
  if (method == FitMethod::Hull) return fit_hull(points, hull);
  if (method == FitMethod::Weighted) return fit_weighted(points, hull);
  return fit_hull_surface(points, hull);
}

std::vector<FitResult> fit_methods(const std::vector<FitMethod>& methods,
                                   const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<Triangle>& triangles) {
  validate_fit_mesh(points, triangles);
  const FitResult mvee = fit_mvee(points);
  std::optional<ConvexHull> hull;
  std::vector<FitResult> results;
  for (FitMethod m : methods) {
    if (m == FitMethod::Mvee) {
      results.push_back(mvee);
    } else if (m == FitMethod::Covariance || m == FitMethod::CovarianceVertices) {
      results.push_back(fit(m, points, triangles));
    } else {
      if (!hull) hull = convex_hull(points);
      results.push_back(m == FitMethod::Hull       ? fit_hull(points, *hull)
                        : m == FitMethod::Weighted ? fit_weighted(points, *hull)
                                                   : fit_hull_surface(points, *hull));
    }
    results.back().mvee_ratio = results.back().volume / mvee.volume;
  }
  return results;
}

}  // namespace ovoid
