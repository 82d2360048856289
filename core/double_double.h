// DoubleDouble: an unevaluated sum hi + lo of two doubles (about 106 significant bits), the
// "wider precision" level of the certified classifier.
//
// Error-free transformations: TwoSum (Knuth, TAOCP vol. 2, §4.2.2), Fast2Sum (Dekker, "A
// floating-point technique for extending the available precision", Numer. Math. 18 (1971)) and
// TwoProd by Veltkamp splitting (Dekker 1971) — no FMA is assumed, since the library is built for
// baseline x86-64. Addition is Joldes, Muller & Popescu's AccurateDWPlusDW ("Tight and rigorous
// error bounds for basic building blocks of double-word arithmetic", ACM TOMS 44 (2017),
// Algorithm 6, relative error <= 3u² + 13u³); multiplication is Dekker's product
// (their DWTimesDW1 family, relative error below 7u²). Bounded<DoubleDouble> (core/bounded.h)
// charges 16u² per operation, comfortably above both.
// Preconditions: no overflow, |hi| < 2^996 (splitting); Bounded checks and gives up otherwise.
#pragma once

#include <cmath>

namespace ovoid {

struct DoubleDouble {
  double hi = 0;
  double lo = 0;
};

namespace dd {

inline DoubleDouble two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

/// Requires |a| >= |b| (or a = 0).
inline DoubleDouble fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

inline DoubleDouble split(double a) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  const double hi = c - (c - a);
  return {hi, a - hi};
}

inline DoubleDouble two_prod(double a, double b) {
  const double p = a * b;
  const DoubleDouble x = split(a), y = split(b);
  const double err = ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo;
  return {p, err};
}

inline DoubleDouble add(const DoubleDouble& x, const DoubleDouble& y) {
  const DoubleDouble s = two_sum(x.hi, y.hi);
  const DoubleDouble t = two_sum(x.lo, y.lo);
  const DoubleDouble v = fast_two_sum(s.hi, s.lo + t.hi);
  return fast_two_sum(v.hi, t.lo + v.lo);
}

inline DoubleDouble negate(const DoubleDouble& x) {
  return {-x.hi, -x.lo};
}

inline DoubleDouble mul(const DoubleDouble& x, const DoubleDouble& y) {
  const DoubleDouble c = two_prod(x.hi, y.hi);
  const double cross = x.hi * y.lo + x.lo * y.hi;
  return fast_two_sum(c.hi, c.lo + cross);
}

}  // namespace dd
}  // namespace ovoid
