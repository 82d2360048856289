// Exact arithmetic for the last level of the certified classifier.
//
// Every double is a dyadic rational m·2^e. Dyadic keeps such numbers exactly (an arbitrary-size
// GMP integer mantissa and a binary exponent) and is closed under +, - and ×; no division and no
// gcd normalisation is ever needed, which makes it several times faster than mpq_class on the
// same expressions. The exact level works on a division-free form of the pair:
//   R = P(q)/n with P(q) the quadratic polynomial matrix of q and n = |q|²; and, in A's frame,
//   G̃ = D̃_B P_B^T P_A D_A,  h̃ = n_A D̃_B P_B^T (c_A - c_B),  κ = b0 b1 b2 n_A n_B,
//   with D̃_B = diag(b1 b2, b0 b2, b0 b1): G = G̃/κ and h = h̃/κ, so B = { u : |G̃u + h̃| <= κ }
//   exactly — the same PairFrame the double paths use, scaled by κ.
// Its positive roots are then counted exactly: by the closed-form Sturm signs of core/roots.h
// where its leading coefficients P and S do not vanish, otherwise by a general Sturm sequence
// (pseudo-remainders with positive multipliers, primitive parts by gcd). Both handle exact double
// roots and touching.
#pragma once

#include <gmpxx.h>

#include <vector>

#include "core/characteristic.h"
#include "core/relation.h"

namespace ovoid {

class Dyadic {
 public:
  Dyadic() = default;
  /// The exact value of a finite double.
  explicit Dyadic(double x);
  /// The exact value of an integer (so that Constant<Dyadic>::of works).
  explicit Dyadic(int k) : mantissa_(k), exponent_(0) {}

  /// mantissa · 2^exponent.
  static Dyadic from_parts(mpz_class mantissa, long exponent);

  int sign() const { return mpz_sgn(mantissa_.get_mpz_t()); }
  bool is_zero() const { return sign() == 0; }
  const mpz_class& mantissa() const { return mantissa_; }
  long exponent() const { return exponent_; }
  /// Nearest double (for diagnostics; may overflow to ±inf).
  double to_double() const;

  friend Dyadic operator+(const Dyadic& x, const Dyadic& y);
  friend Dyadic operator-(const Dyadic& x, const Dyadic& y);
  friend Dyadic operator*(const Dyadic& x, const Dyadic& y);
  friend Dyadic operator-(const Dyadic& x);

 private:
  static Dyadic add(const Dyadic& x, const Dyadic& y, bool subtract);
  void normalize();
  mpz_class mantissa_;
  long exponent_ = 0;
};

/// The pair in A's frame, exactly, scaled by κ: division_free_frame (core/characteristic.h) in
/// Dyadic.
PairFrame<Dyadic> exact_pair_frame(const Ellipsoid& a, const Ellipsoid& b);

/// Number of distinct positive real roots of a polynomial (coefficients low to high, leading
/// coefficient non-zero, p(0) != 0), by an exact Sturm sequence.
int exact_positive_root_count(const std::vector<Dyadic>& polynomial);

/// The exact relation, from the exact characteristic quartic (Theorem 1): the closed-form Sturm
/// signs (core/roots.h) in Dyadic, or the general sequence where the closed form does not apply.
Relation exact_relation(const Ellipsoid& a, const Ellipsoid& b);

/// The exact relation of two spheres (is_sphere() for both): |c_A - c_B|² against (r_A + r_B)².
Relation exact_sphere_relation(const Ellipsoid& a, const Ellipsoid& b);

}  // namespace ovoid
