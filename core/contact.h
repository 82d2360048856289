// ovoid::contact — the Perram–Wertheim contact function of two ellipsoids.
//
// Perram & Wertheim (J. Comput. Phys. 58 (1985)): with Σ = R diag(r²) R^T and r = c_B - c_A,
//   F(λ) = λ(1 - λ) r^T [(1 - λ)Σ_A + λΣ_B]^-1 r,   λ in [0, 1],
// is concave with a single maximum F* at λ*; s = √F* is the factor by which both ellipsoids,
// scaled about their centres, just touch. s > 1 separated, s = 1 touching, s < 1 overlapping.
// At λ* the scaled ellipsoids touch at x = c_A + (1 - λ*) Σ_A C^-1 r (C the bracketed matrix),
// with the common normal ∝ Σ_A^-1 (x - c_A), pointing from A towards B.
//
// Computation: F is affine invariant, so it is evaluated in A's frame (A the unit sphere), where
// Σ_A = I; Σ_B is diagonalised once, after which F and its derivatives are sums of three scalar
// terms. λ* is the root of F' on (0, 1) (F'(0) > 0 > F'(1)), found by Newton steps safeguarded by
// bisection: at most kContactMaxIterations, and the result says whether it converged.
//
// Floating point, not certified: near tangency s is accurate to about 1e-15 relative, so s alone
// cannot decide such pairs; classify (core/classify.h) does.
#pragma once

#include <Eigen/Core>

#include "core/ellipsoid.h"

namespace ovoid {

/// A plane n·x = offset (n unit).
struct Plane {
  Eigen::Vector3d normal;
  double offset;
};

struct Contact {
  double scale;            ///< s = √F*: < 1 overlap, 1 touching, > 1 separated (dimensionless)
  double lambda;           ///< the maximiser λ* in [0, 1]
  Eigen::Vector3d point;   ///< world: where the ellipsoids scaled by s touch (file units)
  Eigen::Vector3d normal;  ///< world, unit: the common normal there, from a towards b
  /// Penetration depth estimate in file units: (1 - s)(σ_A(n) + σ_B(n)), σ the ellipsoids'
  /// support distances from their centres along the normal n. Exact for two spheres
  /// (r_A + r_B - |c_B - c_A|); negative for separated pairs (then it estimates the gap).
  double depth;
  /// For s > 1: the common tangent plane of the scaled ellipsoids, which separates a (below)
  /// from b (above). For s <= 1 the tangent plane at the contact point, separating nothing.
  Plane plane;
  int iterations;  ///< Newton/bisection steps used
  bool converged;  ///< false when kContactMaxIterations was reached first
};

Contact contact(const Ellipsoid& a, const Ellipsoid& b);

}  // namespace ovoid
