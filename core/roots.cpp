#include "core/roots.h"

#include <cmath>

#include "core/bounded.h"
#include "core/exact.h"

namespace ovoid {
namespace {

int sign_of(double x) {
  return (x > 0) - (x < 0);
}

// Sign changes in a sequence, zeros skipped (Sturm's and Descartes' convention).
int sign_changes(const int* signs, int n) {
  int changes = 0, last = 0;
  for (int i = 0; i < n; ++i) {
    if (signs[i] == 0) continue;
    if (last != 0 && signs[i] != last) ++changes;
    last = signs[i];
  }
  return changes;
}

}  // namespace

const char* to_string(Relation relation) {
  switch (relation) {
    case Relation::Separated:
      return "separated";
    case Relation::Touching:
      return "touching";
    case Relation::Overlapping:
      return "overlapping";
  }
  return "?";
}

// The thesis's Sturm sequence (§4.2.1), with f'/4 in place of the misprinted f' (a positive factor
// changes no sign the sequence counts):
//   f2 = p x² + q x + r,  p = 3b²/16a - c/2, q = bc/8a - 3d/4, r = bd/16a - e
//   f3 = s x + t,         s = (3b/4 - aq/p) q/p - (c/2 - ar/p), t = (3b/4 - aq/p) r/p - d/4
//   f4 = u = (q - pt/s) t/s - r
// Special cases: p = 0 → f2 = qx + r and f3 = -(f'/4)(-r/q) (a constant), or f2 = r when q = 0
// too; s = 0 → f3 = t ends the sequence.
int sturm_positive_roots(const Quartic<double>& f) {
  const double a = f.c[4], b = f.c[3], c = f.c[2], d = f.c[1], e = f.c[0];
  int at_zero[5], at_infinity[5], n = 0;
  auto push = [&](double value_at_zero, double leading) {
    at_zero[n] = sign_of(value_at_zero);
    at_infinity[n] = sign_of(leading);
    ++n;
  };
  push(e, a);
  push(d, a);
  const double p = 3 * b * b / (16 * a) - c / 2;
  const double q = b * c / (8 * a) - 3 * d / 4;
  const double r = d * b / (16 * a) - e;
  if (p != 0) {
    push(r, p);
    const double k = 3 * b / 4 - a * q / p;
    const double s = k * q / p - (c / 2 - a * r / p);
    const double t = k * r / p - d / 4;
    if (s != 0) {
      push(t, s);
      const double u = (q - p * t / s) * t / s - r;
      push(u, u);
    } else {
      push(t, t);
    }
  } else if (q != 0) {
    push(r, q);
    const double x = -r / q;
    const double f3 = -(((a * x + 3 * b / 4) * x + c / 2) * x + d / 4);
    push(f3, f3);
  } else {
    push(r, r);
  }
  return sign_changes(at_zero, n) - sign_changes(at_infinity, n);
}

Relation sturm_relation(const Quartic<double>& f) {
  const int roots = sturm_positive_roots(f);
  if (roots >= 2) return Relation::Separated;
  if (roots == 1) return Relation::Touching;
  return Relation::Overlapping;
}

// Δ = (4I³ - J²)/27 with the invariants I = 12ae - 3bd + c² and
// J = 72ace + 9bcd - 27ad² - 27b²e - 2c³ (equal, in exact arithmetic, to the 16-term expansion;
// about 20 multiplications instead of 90).
double quartic_discriminant(const Quartic<double>& f) {
  const double a = f.c[4], b = f.c[3], c = f.c[2], d = f.c[1], e = f.c[0];
  const double i = 12 * a * e - 3 * b * d + c * c;
  const double j = 72 * a * c * e + 9 * b * c * d - 27 * a * d * d - 27 * b * b * e - 2 * c * c * c;
  return (4 * i * i * i - j * j) / 27;
}

// Thesis §4.2.2: two roots are negative, so with Δ > 0 (all roots real and distinct) the number
// of positive roots equals the number V of sign changes of the coefficients.
Relation descartes_relation(const Quartic<double>& f) {
  const int signs[5] = {sign_of(f.c[4]), sign_of(f.c[3]), sign_of(f.c[2]), sign_of(f.c[1]),
                        sign_of(f.c[0])};
  // Only two sign changes can mean two positive roots, so the discriminant (the costly part) is
  // evaluated only then; the answer is the same as evaluating it first.
  if (sign_changes(signs, 5) != 2) return Relation::Overlapping;
  const double disc = quartic_discriminant(f);
  if (disc > 0) return Relation::Separated;
  if (disc == 0) return Relation::Touching;
  return Relation::Overlapping;
}

namespace {

template <class T>
T constant(int k) {
  return Constant<T>::of(k);
}

template <class T>
constexpr bool kExact = false;
template <>
constexpr bool kExact<Dyadic> = true;

double leading_magnitude(const Bounded<double>& x) {
  return x.v;
}
double leading_magnitude(const Bounded<DoubleDouble>& x) {
  return x.v.hi;
}

}  // namespace

// The division-free Sturm sequence of p (derivation in roots.h and above sturm_positive_roots;
// every multiplier removed is positive: 1/4 for f', 1/16 for f2, P²/1024 for f3, S²·16·1024² for
// f4).
template <class T>
SturmDecision sturm_decide(const Quartic<T>& p) {
  constexpr bool exact = kExact<T>;
  const T& b = p.c[3];
  const T& c = p.c[2];
  const T& d = p.c[1];
  const T& e = p.c[0];
  const int sd = d.sign();
  if (sd > 0 && c.sign() > 0 && b.sign() > 0) return {Relation::Overlapping, false};
  if (!exact && sd == 0) return {};

  const T big_p = constant<T>(3) * b * b - constant<T>(8) * c;
  const int sp = big_p.sign();
  if (sp == 0) return {std::nullopt, exact};
  const T big_q = constant<T>(2) * b * c - constant<T>(12) * d;
  const T big_r = b * d - constant<T>(16) * e;
  const int sr = big_r.sign();
  if (!exact && sr == 0) return {};
  const T big_a = constant<T>(3) * b * big_p - constant<T>(4) * big_q;
  const T p2 = big_p * big_p;
  const T big_s = constant<T>(4) * big_r * big_p + big_a * big_q - constant<T>(2) * c * p2;
  const int ss = big_s.sign();
  if (ss == 0) return {std::nullopt, exact};
  const T big_t = big_a * big_r - d * p2;
  const int st = big_t.sign();
  if (!exact && st == 0) return {};

  int at_zero[5] = {1, sd, sr, st, 0};
  int at_infinity[5] = {1, 1, sp, ss, 0};
  int n = 4;
  if (ss != st) {
    const T big_u = big_p * big_t * big_t - big_q * big_t * big_s + big_r * big_s * big_s;
    const int su = big_u.sign();
    if (!exact && su == 0) return {};
    at_zero[4] = at_infinity[4] = -su;
    n = 5;
  }
  const int roots = sign_changes(at_zero, n) - sign_changes(at_infinity, n);
  if (roots == 2) return {Relation::Separated, false};
  if (roots == 0) return {Relation::Overlapping, false};
  if (roots == 1 && exact) return {Relation::Touching, false};
  return {};
}

// Only magnitudes far from 1 need the scaling: the bounds are relative, and the Sturm tail (degree
// up to 12 in the coefficients) overflows only when e is beyond about 2^±64.
template <class T>
Quartic<T> normalized_roots(const Quartic<T>& p) {
  const double e = leading_magnitude(p.c[0]);
  if (!(e > 0x1p-64 && e < 0x1p64)) {
    if (!(e > 0) || !std::isfinite(e)) return p;
    int exponent = 0;
    std::frexp(e, &exponent);
    const int k = exponent / 4;  // σ = 2^k, σ⁴ within a factor 2^4 of e
    Quartic<T> q = p;
    for (int j = 0; j < 4; ++j) q.c[j] = p.c[j].scaled(-k * (4 - j));
    return q;
  }
  return p;
}

template SturmDecision sturm_decide<Bounded<double>>(const Quartic<Bounded<double>>&);
template SturmDecision sturm_decide<Bounded<DoubleDouble>>(const Quartic<Bounded<DoubleDouble>>&);
template SturmDecision sturm_decide<Dyadic>(const Quartic<Dyadic>&);
template Quartic<Bounded<double>> normalized_roots(const Quartic<Bounded<double>>&);
template Quartic<Bounded<DoubleDouble>> normalized_roots(const Quartic<Bounded<DoubleDouble>>&);

}  // namespace ovoid
