// Bounding ellipsoids for meshes: the thesis's methods (ch. 3) and the minimum-volume ellipsoid.
//
// Input: points (the mesh's vertices, any frame and units) and, for the corner-weighted covariance,
// the triangles as index triples. Every method returns an ellipsoid that holds every input point
// by the exact definition of core/ellipsoid.h: each ends in enclose() (core/enclose.h), which
// grows the method's trial ellipsoid about its centre and inflates it by a documented margin.
//
// The methods (FitMethod, and the names the CLI and JSON use):
//   covariance           thesis ch. 3: centre μ = (1/3n) Σ_i (v1+v2+v3) over the n triangles'
//                        corners (a vertex counts once per incident triangle), axes the
//                        eigenvectors of the corner covariance, semi-axes the largest |projection|
//                        of the vertices on each axis, then grown.
//   covariance-vertices  the same with each vertex counted once (differs from the thesis where
//                        valence varies; equal for a point cloud without triangles).
//   hull                 the same on the vertices of the convex hull (qhull, core/hull.h), each
//                        counted once: interior vertices no longer pull the centre (thesis figs
//                        19–20).
//   weighted             thesis figs 21–22: each hull triangle's corners weighted by its area, in
//   the
//                        mean and the covariance. The thesis writes weightingⁱ = areaⁱ / smallest
//                        area and divides by "3n × totalweighting"; the common factor cancels and
//                        the normalisation that makes it a mean is 3 Σ weightingⁱ, so area is used
//                        directly (the smallest hull triangle may have zero area after "Qt").
//   hull-surface         the continuous version: mean and covariance of the hull's surface as a
//                        uniform area distribution (Ericson, Real-Time Collision Detection (2005),
//                        §4.4, after Gottschalk, Lin & Manocha, OBBTree (1996)):
//                        μ = Σ A_i m_i / A,  C = Σ A_i/12 (9 m_i m_iᵀ + p pᵀ + q qᵀ + r rᵀ) / A −
//                        μμᵀ with m_i the centroid of triangle (p, q, r) and A = Σ A_i.
//   mvee                 the minimum-volume enclosing ellipsoid (core/mvee.h), the yardstick.
//
// Precision: centres, axes and semi-axes are computed in double; only the enclosure is exact.
// Preconditions: validate_fit_mesh (core/fit_input.h) — it is called, and throws InputError.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/ellipsoid.h"
#include "core/hull.h"

namespace ovoid {

enum class FitMethod { Covariance, CovarianceVertices, Hull, Weighted, HullSurface, Mvee };

inline constexpr FitMethod kAllFitMethods[] = {
    FitMethod::Covariance, FitMethod::CovarianceVertices, FitMethod::Hull,
    FitMethod::Weighted,   FitMethod::HullSurface,        FitMethod::Mvee};

const char* to_string(FitMethod m);
/// The FitMethod of a name as to_string gives it; nullopt for any other name.
std::optional<FitMethod> parse_fit_method(const std::string& name);

struct FitResult {
  FitMethod method;
  Ellipsoid ellipsoid;  ///< holds every input point exactly; radii in descending order
  double volume = 0;    ///< of ellipsoid, in cubed input units
  /// volume / the MVEE's volume; set by fit_methods, which computes the MVEE (nullopt otherwise).
  std::optional<double> mvee_ratio = std::nullopt;
  int outside_before_grow = 0;  ///< points outside the method's trial ellipsoid (see enclose.h)
  double milliseconds = 0;      ///< the method alone, its hull included where it uses one
  int iterations = 0;           ///< MVEE steps (0 for the direct methods)
  bool converged = true;        ///< false only when the MVEE hit an iteration cap
};

/// One method. Hull-based methods compute the hull (ConvexHull overloads below reuse one).
FitResult fit(FitMethod method, const std::vector<Eigen::Vector3d>& points,
              const std::vector<Triangle>& triangles);

FitResult fit_covariance(const std::vector<Eigen::Vector3d>& points,
                         const std::vector<Triangle>& triangles);
FitResult fit_covariance_vertices(const std::vector<Eigen::Vector3d>& points);
FitResult fit_hull(const std::vector<Eigen::Vector3d>& points, const ConvexHull& hull);
FitResult fit_weighted(const std::vector<Eigen::Vector3d>& points, const ConvexHull& hull);
FitResult fit_hull_surface(const std::vector<Eigen::Vector3d>& points, const ConvexHull& hull);
FitResult fit_mvee(const std::vector<Eigen::Vector3d>& points);

/// The given methods in order, with mvee_ratio set on each (the MVEE is computed once, and the
/// hull once for all hull-based methods; each one's milliseconds includes the hull's).
std::vector<FitResult> fit_methods(const std::vector<FitMethod>& methods,
                                   const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<Triangle>& triangles);

}  // namespace ovoid
