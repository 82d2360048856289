// Filtered<F>: floating-point arithmetic that carries a rigorous bound on its own error.
//
// A Filtered value is a computed value v, a magnitude m >= |v| and a relative coefficient d such
// that |v - x| <= d * m, where x is the exact real value of the same expression evaluated on the
// exact inputs. It is a semi-static filter in the sense of Meyer & Pion ("FPG: a code generator for
// fast and certified geometric predicates", RNC 2008): m is computed at run time alongside v, and d
// depends only on the shape of the expression, so once the arithmetic is inlined the compiler folds
// every d into a constant and a filtered operation costs two floating-point operations, not one.
//
// The rules, with u = 2^-p the unit roundoff of F (round to nearest) and every quantity below the
// value the hardware computes:
//   z = x ± y:  v_z = fl(v_x ± v_y), m_z = fl(m_x + m_y),
//               |v_z - z| <= u|v_z| + d_x m_x + d_y m_y <= (u + (1+u) max(d_x, d_y)) m_z,
//               because fl is monotone (|v_z| <= m_z) and m_x + m_y <= (1+u) m_z.
//   z = x * y:  v_z = fl(v_x v_y), m_z = fl(m_x m_y) + τ,
//               |v_x v_y - x y| <= |v_x||v_y - y| + |y||v_x - x| <= m_x m_y (d_x + d_y + d_x d_y),
//               |v_z - v_x v_y| <= u m_z (τ = 2^-960 absorbs the absolute error of an underflowed
//               product, which never exceeds 2^-1075 <= u τ), so d_z = u + (1+u)(d_x + d_y + d_x
//               d_y).
// d itself is computed in F and rounds; each update multiplies by (1 + 4u) or (1 + 8u), which
// covers the at most three roundings of its formula: (1+4u) >= (1+u)^3 for the sum rule and
// (1+8u) >= (1+u)^5 for the product rule.
// Overflow gives m = inf and NaN gives v = NaN; sign() then answers 0 (unknown), never a wrong
// sign.
//
// Preconditions: inputs are exact (d = 0) or carry a bound derived where they are made (for example
// the rotation of an Ellipsoid). Requires round-to-nearest and no contraction into FMA
// (-ffp-contract=off): the rules assume each operation rounds once.
#pragma once

#include <cmath>
#include <limits>

#include "core/constant.h"

namespace ovoid {

template <class F>
struct Filtered {
  F v;  ///< computed value
  F m;  ///< magnitude bound, m >= |v|
  F d;  ///< relative error coefficient: |v - exact| <= d * m

  /// Unit roundoff of F in round to nearest.
  static constexpr F unit() { return std::numeric_limits<F>::epsilon() / 2; }
  /// Floor added to the magnitude of every product (see the rules above).
  static constexpr F tiny() { return static_cast<F>(0x1p-960); }

  /// An exact input: the double (or long double) given is the exact value.
  static Filtered exact(F x) { return Filtered{x, std::fabs(x), F(0)}; }
  /// x - y for exact inputs x, y: the only error is the rounding of the result, u|v|.
  static Filtered exact_difference(F x, F y) {
    F v = x - y;
    return Filtered{v, std::fabs(v), unit()};
  }

  /// The certified error bound d*m, rounded upwards (fl(fl(d m)(1+4u)) >= d m).
  F bound() const { return d * m * (F(1) + 4 * unit()); }

  /// +1 or -1 when the sign of the exact value is certain, 0 when it is not.
  int sign() const {
    F b = bound();
    if (v > b) return 1;
    if (v < -b) return -1;
    return 0;
  }
};

template <class F>
inline F filtered_sum_coefficient(F dx, F dy) {
  constexpr F u = Filtered<F>::unit();
  return (u + (dx > dy ? dx : dy)) * (F(1) + 4 * u);
}

template <class F>
inline F filtered_product_coefficient(F dx, F dy) {
  constexpr F u = Filtered<F>::unit();
  return (u + dx + dy + dx * dy) * (F(1) + 8 * u);
}

template <class F>
inline Filtered<F> operator+(const Filtered<F>& x, const Filtered<F>& y) {
  return Filtered<F>{x.v + y.v, x.m + y.m, filtered_sum_coefficient(x.d, y.d)};
}

template <class F>
inline Filtered<F> operator-(const Filtered<F>& x, const Filtered<F>& y) {
  return Filtered<F>{x.v - y.v, x.m + y.m, filtered_sum_coefficient(x.d, y.d)};
}

template <class F>
inline Filtered<F> operator-(const Filtered<F>& x) {
  return Filtered<F>{-x.v, x.m, x.d};
}

template <class F>
inline Filtered<F> operator*(const Filtered<F>& x, const Filtered<F>& y) {
  return Filtered<F>{x.v * y.v, x.m * y.m + Filtered<F>::tiny(),
                     filtered_product_coefficient(x.d, y.d)};
}

/// Multiplication by a small exact integer constant (3, 4, 16, ...), treated as an exact input.
template <class F>
inline Filtered<F> operator*(F c, const Filtered<F>& x) {
  return Filtered<F>::exact(c) * x;
}

/// The value and magnitude halves of a Filtered computation, without the error coefficient.
/// The coefficients d depend only on the shape of an expression, never on the data, so a hot
/// path evaluates its expression once in Tracked (two operations per operation) and attaches the
/// d's obtained once from the same expression evaluated in Filtered on placeholder inputs that
/// carry the same input coefficients (see filtered_quartic in core/characteristic.cpp). The m's
/// follow exactly Filtered's rules, so the combination is the Filtered result.
template <class F>
struct Tracked {
  F v;
  F m;
  static Tracked exact(F x) { return Tracked{x, std::fabs(x)}; }
  static Tracked exact_difference(F x, F y) {
    F v = x - y;
    return Tracked{v, std::fabs(v)};
  }
};

template <class F>
inline Tracked<F> operator+(const Tracked<F>& x, const Tracked<F>& y) {
  return Tracked<F>{x.v + y.v, x.m + y.m};
}
template <class F>
inline Tracked<F> operator-(const Tracked<F>& x, const Tracked<F>& y) {
  return Tracked<F>{x.v - y.v, x.m + y.m};
}
template <class F>
inline Tracked<F> operator-(const Tracked<F>& x) {
  return Tracked<F>{-x.v, x.m};
}
template <class F>
inline Tracked<F> operator*(const Tracked<F>& x, const Tracked<F>& y) {
  return Tracked<F>{x.v * y.v, x.m * y.m + Filtered<F>::tiny()};
}

template <class F>
struct Constant<Filtered<F>> {
  static Filtered<F> of(int k) { return Filtered<F>::exact(F(k)); }
};
template <class F>
struct Constant<Tracked<F>> {
  static Tracked<F> of(int k) { return Tracked<F>::exact(F(k)); }
};

}  // namespace ovoid
