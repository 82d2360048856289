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
//   has an exact negative double root (every pair of spheres), where Δ = 0 (../shared/STUDY.md §2).
//
// And the certified one, for the filtered scalar types of core/filtered.h:
// - certified_sturm: the same Sturm sequence, division-free, every sign decided with its error
//   bound; nullopt where any sign that matters is uncertain.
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

/// Certified Sturm count on the monic p(λ) of rearranged_from_frame, whose constant term is known
/// to be positive. Division-free form of the sequence (all multipliers positive):
///   P = 3b² - 8c, Q = 2bc - 12d, R = bd - 16e        (f2 ∝ P λ² + Q λ + R)
///   A = 3bP - 4Q, S = 4RP + AQ - 2cP², T = AR - dP²  (f3 ∝ S λ + T)
///   U = PT² - QTS + RS²                              (f4 ∝ -U)
/// for p = λ⁴ + bλ³ + cλ² + dλ + e. Returns the relation when every sign that matters is certain:
/// d, R, T, P, S always; U only where T and S differ in sign (where they agree, f4's sign — or
/// its vanishing at an exact negative double root — changes both counts alike). Otherwise nullopt.
/// Never returns Touching: tangency makes U vanish exactly, which no filter can certify.
template <class F>
std::optional<Relation> certified_sturm(const Quartic<Filtered<F>>& p);

}  // namespace ovoid
