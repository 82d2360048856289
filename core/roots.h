// Positive roots of the characteristic quartic: Sturm sequences and Descartes' rule of signs.
//
// Theorem 1 of Wang, Wang & Kim (CAGD 18 (2001)) reads the relation of two ellipsoids off the
// positive roots of f(λ) = det(λA + B): two distinct → separated, one double → touching, none →
// overlapping. f always has two negative roots (thesis §4.1.1.1), so at most two are positive.
//
// The thesis's two root tests, in plain double (fast, and wrong near tangency — the benchmark
// measures how often):
// - sturm_relation: the Sturm sequence f, f', f2, f3, f4 evaluated only by its leading
//   coefficients (at +∞) and constant terms (at 0), with the thesis's special cases where the
//   leading coefficients p of f2 or s of f3 vanish (thesis §4.2.1; erratum: f'/4 is used).
// - descartes_relation: the discriminant Δ, then the sign changes V of the coefficients: Δ > 0 and
//   V = 2 → separated, Δ = 0 and V = 2 → touching, otherwise overlapping (thesis §4.2.2, with the
//   standard quartic discriminant in place of the garbled resolvent formula). Wrong whenever f
//   has an exact negative double root (every pair of spheres): Δ, the product of the squared
//   differences of the roots, is then 0 whatever the positive roots are, and the test answers
//   "touching". The thesis sees Δ's sensitivity to rounding at a double root (§4.2.2, "Precise
//   result in calculating the discriminant is required") and leaves it to further study (§6.2).
//
// And the certified one, for the bounded and exact scalar types:
// - sturm_decide: the same Sturm sequence, division-free, every sign decided with its error
//   bound or exactly.
#pragma once

#include <optional>

#include "core/characteristic.h"
#include "core/relation.h"

namespace ovoid {

/// Thesis Sturm variant on any quartic with c[4] != 0 (plain double).
Relation sturm_relation(const Quartic<double>& f);

/// Thesis Descartes variant on any quartic with c[4] != 0 (plain double).
Relation descartes_relation(const Quartic<double>& f);

/// The discriminant of c4 x^4 + c3 x^3 + c2 x^2 + c1 x + c0 (the standard 16-term expansion).
double quartic_discriminant(const Quartic<double>& f);

/// Number of distinct positive roots of the quartic counted by the thesis's Sturm sequence in
/// double (0, 1 or 2 for a characteristic quartic; other values only through rounding).
int sturm_positive_roots(const Quartic<double>& f);

/// The closed-form Sturm test on the monic p(λ) = λ⁴ + bλ³ + cλ² + dλ + e of
/// rearranged_from_frame (e > 0 is known), division-free, every multiplier removed positive:
///   P = 3b² - 8c, Q = 2bc - 12d, R = bd - 16e        (f2 ∝ P λ² + Q λ + R)
///   A = 3bP - 4Q, S = 4RP + AQ - 2cP², T = AR - dP²  (f3 ∝ S λ + T)
///   U = PT² - QTS + RS²                              (f4 ∝ -U)
/// Signs at 0: (+, d, R, T, -U); at +∞: (+, +, P, S, -U); the number of distinct positive roots
/// is the difference of their sign changes. First, b, c, d > 0 means no sign change at all
/// (Descartes): overlap.
/// For T = Bounded<double> or Bounded<DoubleDouble> (core/bounded.h) a sign is either certain or
/// unknown, and the answer is given only when every sign that matters is certain: U's sign
/// matters only where T and S differ in sign (where they agree, f4 — or its vanishing at an exact
/// negative double root, as for every pair of spheres — changes both counts alike). Such a test
/// never answers Touching (tangency makes U vanish exactly).
/// For T = Dyadic every sign is exact, zeros are skipped as Sturm's theorem wants, and the
/// answer is always given — except where P or S vanishes exactly and the closed form does not
/// apply: then needs_general_sequence is set (see exact_positive_root_count in core/exact.h).
struct SturmDecision {
  std::optional<Relation> relation;
  bool needs_general_sequence = false;
};
template <class T>
SturmDecision sturm_decide(const Quartic<T>& p);

/// p(σμ)/σ⁴ for σ = 2^k near e^(1/4): the same roots divided by σ, coefficients of comparable
/// size (exact power-of-two scaling of the bounded values).
template <class T>
Quartic<T> normalized_roots(const Quartic<T>& p);

}  // namespace ovoid
