#include "core/exact.h"

#include "core/roots.h"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace ovoid {

Dyadic::Dyadic(double x) {
  assert(std::isfinite(x));
  if (x == 0.0) return;
  int e = 0;
  const double f = std::frexp(x, &e);  // x = f 2^e, 0.5 <= |f| < 1, exact for subnormals too
  mantissa_ = std::ldexp(f, 53);       // an integer below 2^53: exact
  exponent_ = e - 53;
  normalize();
}

double Dyadic::to_double() const {
  if (is_zero()) return 0.0;
  long e = 0;
  const double f = mpz_get_d_2exp(&e, mantissa_.get_mpz_t());
  return std::ldexp(f, static_cast<int>(e + exponent_));
}

Dyadic Dyadic::from_parts(mpz_class mantissa, long exponent) {
  Dyadic r;
  r.mantissa_ = std::move(mantissa);
  r.exponent_ = exponent;
  r.normalize();
  return r;
}

void Dyadic::normalize() {
  if (is_zero()) {
    exponent_ = 0;
    return;
  }
  const mp_bitcnt_t zeros = mpz_scan1(mantissa_.get_mpz_t(), 0);
  if (zeros > 0) {
    mpz_tdiv_q_2exp(mantissa_.get_mpz_t(), mantissa_.get_mpz_t(), zeros);
    exponent_ += static_cast<long>(zeros);
  }
}

Dyadic Dyadic::add(const Dyadic& x, const Dyadic& y, bool subtract) {
  if (y.is_zero()) return x;
  if (x.is_zero()) return subtract ? -y : y;
  Dyadic r;
  mpz_ptr m = r.mantissa_.get_mpz_t();
  if (x.exponent_ >= y.exponent_) {
    mpz_mul_2exp(m, x.mantissa_.get_mpz_t(), static_cast<mp_bitcnt_t>(x.exponent_ - y.exponent_));
    if (subtract) {
      mpz_sub(m, m, y.mantissa_.get_mpz_t());
    } else {
      mpz_add(m, m, y.mantissa_.get_mpz_t());
    }
    r.exponent_ = y.exponent_;
  } else {
    mpz_mul_2exp(m, y.mantissa_.get_mpz_t(), static_cast<mp_bitcnt_t>(y.exponent_ - x.exponent_));
    if (subtract) {
      mpz_sub(m, x.mantissa_.get_mpz_t(), m);
    } else {
      mpz_add(m, x.mantissa_.get_mpz_t(), m);
    }
    r.exponent_ = x.exponent_;
  }
  r.normalize();
  return r;
}

Dyadic operator+(const Dyadic& x, const Dyadic& y) {
  return Dyadic::add(x, y, false);
}
Dyadic operator-(const Dyadic& x, const Dyadic& y) {
  return Dyadic::add(x, y, true);
}

Dyadic operator*(const Dyadic& x, const Dyadic& y) {
  Dyadic r;
  if (x.is_zero() || y.is_zero()) return r;
  mpz_mul(r.mantissa_.get_mpz_t(), x.mantissa_.get_mpz_t(), y.mantissa_.get_mpz_t());
  r.exponent_ = x.exponent_ + y.exponent_;  // odd times odd: still normalised
  return r;
}

Dyadic operator-(const Dyadic& x) {
  Dyadic r = x;
  mpz_neg(r.mantissa_.get_mpz_t(), r.mantissa_.get_mpz_t());
  return r;
}

namespace {

using Polynomial = std::vector<Dyadic>;  // coefficients low to high, no zero leading coefficient

void trim(Polynomial& p) {
  while (!p.empty() && p.back().is_zero()) p.pop_back();
}

Polynomial derivative(const Polynomial& p) {
  Polynomial d;
  for (size_t k = 1; k < p.size(); ++k) d.push_back(Dyadic(static_cast<int>(k)) * p[k]);
  trim(d);
  return d;
}

// Divides the coefficients by the gcd of their mantissas (a positive integer): sizes stay small
// and signs are unchanged.
void make_primitive(Polynomial& p) {
  if (p.empty()) return;
  mpz_class g = abs(p[0].mantissa());
  for (size_t k = 1; k < p.size() && g != 1; ++k) {
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), p[k].mantissa().get_mpz_t());
  }
  if (g == 1 || g == 0) return;
  for (Dyadic& c : p) {
    mpz_class m = c.mantissa();
    mpz_divexact(m.get_mpz_t(), m.get_mpz_t(), g.get_mpz_t());
    c = Dyadic::from_parts(std::move(m), c.exponent());
  }
}

// The next Sturm element: -rem(f, g) up to a positive factor. The pseudo-division multiplies the
// running remainder by lc(g) once per step, so the result is lc(g)^steps rem(f, g); its sign is
// corrected when lc(g) < 0 and steps is odd.
Polynomial next_sturm(const Polynomial& f, const Polynomial& g) {
  Polynomial r = f;
  const Dyadic& lead = g.back();
  const size_t dg = g.size() - 1;
  int steps = 0;
  while (!r.empty() && r.size() - 1 >= dg) {
    const Dyadic c = r.back();
    const size_t shift = r.size() - 1 - dg;
    for (Dyadic& x : r) x = lead * x;
    for (size_t k = 0; k <= dg; ++k) r[k + shift] = r[k + shift] - c * g[k];
    assert(r.back().is_zero());
    trim(r);
    ++steps;
  }
  const bool flip = !(lead.sign() < 0 && (steps % 2) == 1);  // -rem, times sign(lc^steps)
  if (flip) {
    for (Dyadic& x : r) x = -x;
  }
  make_primitive(r);
  return r;
}

}  // namespace

int exact_positive_root_count(const Polynomial& polynomial) {
  Polynomial p0 = polynomial;
  trim(p0);
  if (p0.empty() || p0[0].is_zero()) throw std::logic_error("exact_positive_root_count: p(0) = 0");
  std::vector<Polynomial> sequence;
  sequence.push_back(p0);
  Polynomial p1 = derivative(p0);
  if (!p1.empty()) sequence.push_back(p1);
  while (sequence.size() >= 2) {
    Polynomial next = next_sturm(sequence[sequence.size() - 2], sequence.back());
    if (next.empty()) break;
    sequence.push_back(std::move(next));
  }
  int changes_at_zero = 0, changes_at_infinity = 0, last_zero = 0, last_infinity = 0;
  for (const Polynomial& s : sequence) {
    const int at_zero = s[0].sign();
    const int at_infinity = s.back().sign();
    if (at_zero != 0) {
      if (last_zero != 0 && at_zero != last_zero) ++changes_at_zero;
      last_zero = at_zero;
    }
    if (last_infinity != 0 && at_infinity != last_infinity) ++changes_at_infinity;
    last_infinity = at_infinity;
  }
  return changes_at_zero - changes_at_infinity;
}

PairFrame<Dyadic> exact_pair_frame(const Ellipsoid& a, const Ellipsoid& b) {
  return division_free_frame<Dyadic>(frame_inputs(a, b), [](double x) { return Dyadic(x); });
}

Relation exact_relation(const Ellipsoid& a, const Ellipsoid& b) {
  const Quartic<Dyadic> p = rearranged_from_frame(exact_pair_frame(a, b));
  const SturmDecision closed_form = sturm_decide(p);
  if (closed_form.relation) return *closed_form.relation;
  const int roots = exact_positive_root_count(Polynomial(p.c, p.c + 5));
  switch (roots) {
    case 0:
      return Relation::Overlapping;
    case 1:
      return Relation::Touching;
    case 2:
      return Relation::Separated;
    default:
      throw std::logic_error("exact_relation: impossible positive root count");
  }
}

Relation exact_sphere_relation(const Ellipsoid& a, const Ellipsoid& b) {
  Dyadic distance2;
  for (int i = 0; i < 3; ++i) {
    const Dyadic d = Dyadic(a.center()(i)) - Dyadic(b.center()(i));
    distance2 = distance2 + d * d;
  }
  const Dyadic reach = Dyadic(a.radii()(0)) + Dyadic(b.radii()(0));
  const int s = (distance2 - reach * reach).sign();
  if (s > 0) return Relation::Separated;
  if (s == 0) return Relation::Touching;
  return Relation::Overlapping;
}

}  // namespace ovoid
