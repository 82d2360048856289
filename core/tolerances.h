// Named tolerances and iteration caps of ovoid's core, each with its unit and its reason.
//
// The certified classifier (core/classify.h) uses none of these: it decides signs with derived
// error bounds (core/filtered.h) and exact arithmetic (core/exact.h). These constants govern the
// iterative, approximate parts: the contact function, the generators of test data and the
// bounding-ellipsoid fits (whose enclosure is nevertheless exact, see core/enclose.h).
#pragma once

namespace ovoid {

/// Cap on safeguarded Newton steps when maximising the Perram–Wertheim function over λ in [0, 1].
/// The function is concave, so bisection alone halves the bracket each step: 64 steps reach the
/// resolution of a double from any start. Reaching the cap is reported, never hidden.
inline constexpr int kContactMaxIterations = 64;

/// Stop the contact iteration when the bracket on λ is narrower than this (dimensionless, λ is in
/// [0, 1]). F is flat at its maximum, so s = √F is then accurate to about machine precision.
inline constexpr double kContactLambdaTolerance = 1e-15;

// --- Bounding ellipsoids (core/fit.h, core/mvee.h, core/hull.h) ---

/// Relative duality-gap tolerance of the minimum-volume enclosing ellipsoid (dimensionless): the
/// iteration stops when every point p satisfies κ(p) <= (1 + ε)(d + 1) in the lifted problem
/// (Todd & Yildirim 2007, §2). The ellipsoid E(u) grown by √(1 + ε(d+1)/d) then encloses every
/// point, and since det Σ(u) <= det Σ(u*) (u* maximises log det M = log det Σ), its volume is
/// within (1 + ε(d+1)/d)^(d/2) - 1 ≈ 2ε of the minimum: 2e-10 relative, far below any ratio
/// reported, and tight enough that radii recovered from points on an ellipsoid are within 1e-6.
inline constexpr double kMveeTolerance = 1e-10;

/// Cap on Todd–Yildirim steps (Frank–Wolfe or away steps), summed over all active-set rounds.
/// With away steps the iteration converges linearly (Ahipasaoglu, Sun & Todd 2008); on the meshes
/// and samples in the tests it needs a few thousand. Reaching the cap is reported
/// (converged = false) and the result is still grown to enclose every point.
inline constexpr int kMveeMaxIterations = 200000;

/// Cap on active-set rounds of the MVEE: each round solves on the active set, then scans every
/// point and adds the worst violators. Each round adds at least one point, and in practice the
/// support (at most d(d+3)/2 = 9 points for a generic input) is found in a dozen rounds.
inline constexpr int kMveeMaxRounds = 200;

/// The MVEE's Newton finish (core/mvee.cpp) starts once max κ <= (1 + this)(d + 1): close enough
/// to the optimum that the support is usually identified (dimensionless).
inline constexpr double kMveeNewtonStart = 1e-3;

/// Cap on Newton steps per finish attempt; Newton converges quadratically, a handful suffice.
inline constexpr int kMveeNewtonMaxIterations = 20;

/// Cap on step halvings in one Newton step's line search (2^-30 ≈ 1e-9 of the full step); a step
/// that does not increase log det M by then ends the finish, and first-order steps go on.
inline constexpr int kMveeNewtonMaxHalvings = 30;

/// Points added to the MVEE active set per round at most (the largest violators of the scan).
inline constexpr int kMveeAddPerRound = 64;

/// Every so many Todd–Yildirim steps the moment matrix and κ are recomputed from the weights
/// instead of by rank-one updates, so that rounding error does not accumulate.
inline constexpr int kMveeRefreshInterval = 64;

/// Inputs whose covariance has λ_min <= kFitFlatness · λ_max (dimensionless) are treated as flat
/// (coplanar or collinear): an enclosing ellipsoid would need a semi-axis below ~1e-6 of the
/// largest, and fit rejects them with InputError instead of returning a needle or a disc.
inline constexpr double kFitFlatness = 1e-12;

/// Points whose double rounding, max |coordinate| 2^-53, is more than kFitMaxOffsetRounding of
/// their spread (the largest side of their box) are refused by the fits (dimensionless): a mesh 1
/// across may sit up to about 10^10 from the origin. qhull found a unit tetrahedron at 1e15 flat.
inline constexpr double kFitMaxOffsetRounding = 1e-6;

/// The range of fit input (file units): coordinates up to kFitMaxCoordinate in magnitude and a
/// spread (the box's largest side) of at least kFitMinSize. The covariances square the coordinates
/// and the volumes cube them: a tetrahedron 1e200 across had covariance eigenvalues NaN and was
/// called flat.
inline constexpr double kFitMaxCoordinate = 1e100;
inline constexpr double kFitMinSize = 1e-100;

/// Relative margin by which every fitted ellipsoid's semi-axes are inflated after the
/// double-precision grow step, so that every input point is inside by the exact definition
/// (core/ellipsoid.h). The rounding error of a computed level is below 256 u (r_max / r_min)
/// relative (derivation in core/enclose.cpp); the margin used is the larger of this constant and
/// 512 u (r_max / r_min), i.e. 1e-9 for any aspect up to 1:17,000.
inline constexpr double kFitEnclosureMargin = 1e-9;

/// Cap on grow-and-verify passes of the enclosure step (one suffices; the cap guards the loop).
inline constexpr int kFitGrowMaxPasses = 4;

}  // namespace ovoid
