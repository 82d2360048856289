// Bounded<T>: a value with a rigorous running bound on its absolute error.
//
// Where core/filtered.h bounds errors by magnitudes (cheap, but pessimistic through long chains of
// cancelling products), Bounded tracks e >= |v - exact| from the actual computed values — the
// running error analysis of Wilkinson (Higham, "Accuracy and Stability of Numerical Algorithms",
// §3.3) made rigorous by rounding every bound upwards:
//   z = x ± y:  e_z = (e_x + e_y + ρ|v_z| + η)(1 + 4u)
//   z = x * y:  e_z = (|v_x|' e_y + |v_y|' e_x + e_x e_y + ρ|v_z| + 4η)(1 + 8u)
// with ρ the relative rounding error of one operation of T (u = 2^-53 for double; 16u² for
// DoubleDouble, above the published bounds, see core/double_double.h), |v|' an upper bound of |v|
// (|hi|(1 + 2u) for DoubleDouble), η = 2^-1020 absorbing any underflow, and (1 + 4u), (1 + 8u)
// covering the roundings of the bound's own formula (at most three and five, each <= (1 + u)).
// Overflow or a magnitude beyond 2^900 (DoubleDouble's splitting limit is 2^996) gives e = inf,
// and NaN gives v = NaN: sign() then answers 0 (unknown), never a wrong sign.
#pragma once

#include <cmath>
#include <limits>

#include "core/constant.h"
#include "core/double_double.h"

namespace ovoid {

template <class T>
struct Bounded;

template <>
struct Bounded<double> {
  double v = 0;
  double e = 0;

  static constexpr double kU = kUnitRoundoff;
  static constexpr double kEta = 0x1p-1020;

  static Bounded exact(double x) { return {x, 0}; }
  double magnitude() const { return std::fabs(v); }
  /// +1 / -1 when the exact value's sign is certain, 0 otherwise.
  int sign() const {
    if (v > e) return 1;
    if (v < -e) return -1;
    return 0;
  }
  /// x·2^k, exactly scaled value; the bound is scaled and absorbs any underflow.
  Bounded scaled(int k) const { return {std::ldexp(v, k), std::ldexp(e, k) * (1 + 2 * kU) + kEta}; }
};

inline Bounded<double> operator+(const Bounded<double>& x, const Bounded<double>& y) {
  using B = Bounded<double>;
  const double v = x.v + y.v;
  return {v, (x.e + y.e + B::kU * std::fabs(v) + B::kEta) * (1 + 4 * B::kU)};
}
inline Bounded<double> operator-(const Bounded<double>& x, const Bounded<double>& y) {
  using B = Bounded<double>;
  const double v = x.v - y.v;
  return {v, (x.e + y.e + B::kU * std::fabs(v) + B::kEta) * (1 + 4 * B::kU)};
}
inline Bounded<double> operator-(const Bounded<double>& x) {
  return {-x.v, x.e};
}
inline Bounded<double> operator*(const Bounded<double>& x, const Bounded<double>& y) {
  using B = Bounded<double>;
  const double v = x.v * y.v;
  return {v, (std::fabs(x.v) * y.e + std::fabs(y.v) * x.e + x.e * y.e + B::kU * std::fabs(v) +
              4 * B::kEta) *
                 (1 + 8 * B::kU)};
}

template <>
struct Bounded<DoubleDouble> {
  DoubleDouble v;
  double e = 0;

  static constexpr double kU = kUnitRoundoff;
  static constexpr double kRho = 16 * kU * kU;
  static constexpr double kEta = 0x1p-1020;
  static constexpr double kLimit = 0x1p900;

  static Bounded exact(double x) { return {DoubleDouble{x, 0}, 0}; }
  /// An upper bound of |v|.
  double magnitude() const { return std::fabs(v.hi) * (1 + 2 * kU); }
  int sign() const {
    // |v - hi| = |lo| <= u|hi|, so v's sign is hi's when |hi| - |lo| exceeds the bound.
    const double low = (std::fabs(v.hi) - std::fabs(v.lo)) * (1 - 2 * kU);
    if (!(low > e)) return 0;
    return v.hi > 0 ? 1 : -1;
  }
  Bounded scaled(int k) const {
    return {DoubleDouble{std::ldexp(v.hi, k), std::ldexp(v.lo, k)},
            std::ldexp(e, k) * (1 + 2 * kU) + kEta};
  }
};

namespace detail {
inline double bounded_dd_error(double e, const DoubleDouble& v) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return std::fabs(v.hi) < Bounded<DoubleDouble>::kLimit ? e : inf;
}
}  // namespace detail

inline Bounded<DoubleDouble> operator+(const Bounded<DoubleDouble>& x,
                                       const Bounded<DoubleDouble>& y) {
  using B = Bounded<DoubleDouble>;
  const DoubleDouble v = dd::add(x.v, y.v);
  const double e =
      (x.e + y.e + B::kRho * std::fabs(v.hi) * (1 + 2 * B::kU) + B::kEta) * (1 + 4 * B::kU);
  return {v, detail::bounded_dd_error(e, v)};
}
inline Bounded<DoubleDouble> operator-(const Bounded<DoubleDouble>& x) {
  return {dd::negate(x.v), x.e};
}
inline Bounded<DoubleDouble> operator-(const Bounded<DoubleDouble>& x,
                                       const Bounded<DoubleDouble>& y) {
  return x + (-y);
}
inline Bounded<DoubleDouble> operator*(const Bounded<DoubleDouble>& x,
                                       const Bounded<DoubleDouble>& y) {
  using B = Bounded<DoubleDouble>;
  if (!(std::fabs(x.v.hi) < B::kLimit && std::fabs(y.v.hi) < B::kLimit)) {
    return {DoubleDouble{x.v.hi * y.v.hi, 0}, std::numeric_limits<double>::infinity()};
  }
  const DoubleDouble v = dd::mul(x.v, y.v);
  const double e = (x.magnitude() * y.e + y.magnitude() * x.e + x.e * y.e +
                    B::kRho * std::fabs(v.hi) * (1 + 2 * B::kU) + 4 * B::kEta) *
                   (1 + 8 * B::kU);
  return {v, detail::bounded_dd_error(e, v)};
}

template <class T>
struct Constant<Bounded<T>> {
  static Bounded<T> of(int k) { return Bounded<T>::exact(k); }
};

}  // namespace ovoid
