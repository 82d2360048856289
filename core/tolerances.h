// Named tolerances and iteration caps of ovoid's core, each with its unit and its reason.
//
// The certified classifier (core/classify.h) uses none of these: it decides signs with derived
// error bounds (core/filtered.h) and exact arithmetic (core/exact.h). These constants govern the
// iterative, approximate parts: the contact function and the generators of test data.
#pragma once

namespace ovoid {

/// Cap on safeguarded Newton steps when maximising the Perram–Wertheim function over λ in [0, 1].
/// The function is concave, so bisection alone halves the bracket each step: 64 steps reach the
/// resolution of a double from any start. Reaching the cap is reported, never hidden.
inline constexpr int kContactMaxIterations = 64;

/// Stop the contact iteration when the bracket on λ is narrower than this (dimensionless, λ is in
/// [0, 1]). F is flat at its maximum, so s = √F is then accurate to about machine precision.
inline constexpr double kContactLambdaTolerance = 1e-15;

}  // namespace ovoid
