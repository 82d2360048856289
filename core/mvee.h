// ovoid::minimum_volume_ellipsoid — the minimum-volume enclosing ellipsoid (Löwner–John) of a
// 3-D point set, to a stated tolerance, grown to enclose every point exactly.
//
// The yardstick of the bounding-ellipsoid fits (core/fit.h; thesis ch. 3 and ../shared/STUDY.md
// §1).
//
// Algorithm. Khachiyan's first-order method in the form of Todd & Yildirim ("On Khachiyan's
// algorithm for the computation of minimum-volume enclosing ellipsoids", Discrete Applied Math.
// 155 (2007)) with Wolfe–Atwood away steps, from the Kumar–Yildirim initial weights ("Minimum-
// volume enclosing ellipsoids and core sets", JOTA 126 (2005), Algorithm 3.1): the points are
// lifted to q = (p, 1) in R^4, weights u on the points define M(u) = Σ u_i q_i q_iᵀ and
// κ_i = q_iᵀ M(u)^-1 q_i; each step moves weight toward the point of largest κ (or away from the
// supported point of smallest κ) by the exact line-search step of the log-det objective, updating
// M^-1 and every κ by a rank-one formula (recomputed from the weights every kMveeRefreshInterval
// steps). It stops when max κ <= (1 + kMveeTolerance)(d + 1), d = 3.
//
// Departure, for speed: a Newton finish. Once max κ <= (1 + kMveeNewtonStart)(d + 1), Newton's
// method on the face of the current support (at most 10 points) is tried every
// kMveeRefreshInterval steps; the first-order method converges linearly and slowly on meshes
// (about 10^5 steps for ε = 1e-10 on the skull, against some 3,500 with the finish). The stopping
// test is the same, so the guarantee does not depend on the finish.
//
// Departure, for speed: an active-set (core-set) iteration. The method runs on a small active set
// (the Kumar–Yildirim points plus the extreme points along 13 fixed directions); then every input
// point's κ is computed with the active set's M^-1 and, if any exceeds the bound, up to
// kMveeAddPerRound of the largest violators join the set and the method resumes, warm. The
// stopping test is thus always checked on every input point, so the result is the same
// ε-approximate MVEE as the method run on all points (or on the hull's vertices), without
// computing a hull. Points are translated and scaled to the unit box first (conditioning only).
//
// Result. E(u) = { x : (x - c)ᵀ (d Σ)^-1 (x - c) <= 1 }, c = Σ u_i p_i, Σ = Σ u_i (p_i - c)(p_i -
// c)ᵀ, holds every point to within level 1 + ε(d+1)/d, and grown to level 1 its volume is within
// (1 + ε(d+1)/d)^(d/2) ≈ 1 + 2ε of the minimum (core/tolerances.h, kMveeTolerance); it is then
// passed through enclose() (core/enclose.h), which grows it to hold every point by the exact
// definition. Frame and units: those of the points. Preconditions: validate_fit_points
// (core/fit_input.h); it is called, and throws InputError.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/ellipsoid.h"
#include "core/tolerances.h"

namespace ovoid {

struct MveeResult {
  Ellipsoid ellipsoid;          ///< encloses every point exactly
  int outside_before_grow = 0;  ///< points with level > 1 against E(u), before enclose's grow
  int iterations = 0;           ///< Todd–Yildirim steps, all rounds together
  int newton_steps = 0;         ///< steps of the Newton finish (see mvee.cpp), all rounds together
  int rounds = 0;               ///< active-set rounds (solve, then scan every point)
  int active_points = 0;        ///< size of the final active set
  int support_points = 0;       ///< points of positive weight at the end
  double gap = 0;               ///< max over all points of κ/(d+1) - 1 at the end (<= tolerance)
  bool converged = false;       ///< gap <= kMveeTolerance within the iteration and round caps
  double milliseconds = 0;
};

/// tolerance: ε of the stopping test (dimensionless, > 0); kMveeTolerance unless a caller (a
/// study of speed against accuracy) asks for another.
MveeResult minimum_volume_ellipsoid(const std::vector<Eigen::Vector3d>& points,
                                    double tolerance = kMveeTolerance);

}  // namespace ovoid
