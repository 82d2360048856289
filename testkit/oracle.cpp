#include "testkit/oracle.h"

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

namespace ovoid::testkit {
namespace {

using Rational = mpq_class;
using Poly = std::vector<Rational>;  // low to high
using Matrix4 = std::array<std::array<Rational, 4>, 4>;

Rational exact(double x) { return Rational(x); }  // mpq_set_d is exact for finite doubles

Matrix4 world_quadric(const Ellipsoid& e) {
  const Eigen::Quaterniond& q = e.orientation();
  const Rational w = exact(q.w()), x = exact(q.x()), y = exact(q.y()), z = exact(q.z());
  const Rational n = w * w + x * x + y * y + z * z;
  Rational r[3][3];
  r[0][0] = (w * w + x * x - y * y - z * z) / n;
  r[1][1] = (w * w - x * x + y * y - z * z) / n;
  r[2][2] = (w * w - x * x - y * y + z * z) / n;
  r[0][1] = 2 * (x * y - w * z) / n;
  r[1][0] = 2 * (x * y + w * z) / n;
  r[0][2] = 2 * (x * z + w * y) / n;
  r[2][0] = 2 * (x * z - w * y) / n;
  r[1][2] = 2 * (y * z - w * x) / n;
  r[2][1] = 2 * (y * z + w * x) / n;
  Rational inv2[3];
  for (int k = 0; k < 3; ++k) {
    const Rational rk = exact(e.radii()(k));
    inv2[k] = 1 / (rk * rk);
  }
  // Q = R diag(1/r²) R^T; A = [Q, -Qc; -c^T Q, c^T Q c - 1].
  Rational qm[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      qm[i][j] = 0;
      for (int k = 0; k < 3; ++k) qm[i][j] += r[i][k] * inv2[k] * r[j][k];
    }
  }
  const Rational c[3] = {exact(e.center()(0)), exact(e.center()(1)), exact(e.center()(2))};
  Matrix4 a;
  Rational cqc = 0;
  for (int i = 0; i < 3; ++i) {
    Rational qc = 0;
    for (int j = 0; j < 3; ++j) {
      a[i][j] = qm[i][j];
      qc += qm[i][j] * c[j];
    }
    a[i][3] = -qc;
    a[3][i] = -qc;
    cqc += c[i] * qc;
  }
  a[3][3] = cqc - 1;
  return a;
}

Poly multiply(const Poly& p, const Poly& q) {
  Poly r(p.size() + q.size() - 1, Rational(0));
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  }
  return r;
}

void trim(Poly& p) {
  while (!p.empty() && p.back() == 0) p.pop_back();
}

// det(λA + B) by Leibniz: the sum over the 24 permutations σ of sign(σ) Π_i (λ A_iσ(i) + B_iσ(i)).
Poly characteristic(const Matrix4& a, const Matrix4& b) {
  Poly f(5, Rational(0));
  int perm[4] = {0, 1, 2, 3};
  auto parity = [](const int* p) {
    int inversions = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) inversions += p[i] > p[j];
    return inversions % 2 ? -1 : 1;
  };
  do {
    Poly term{Rational(1)};
    for (int i = 0; i < 4; ++i) term = multiply(term, Poly{b[i][perm[i]], a[i][perm[i]]});
    const int s = parity(perm);
    for (size_t k = 0; k < term.size(); ++k) f[k] += s > 0 ? term[k] : Rational(-term[k]);
  } while (std::next_permutation(perm, perm + 4));
  trim(f);
  return f;
}

// Euclidean remainder of f by g over the rationals.
Poly remainder(Poly f, const Poly& g) {
  while (!f.empty() && f.size() >= g.size()) {
    const Rational factor = f.back() / g.back();
    const size_t shift = f.size() - g.size();
    for (size_t k = 0; k < g.size(); ++k) f[k + shift] -= factor * g[k];
    f.pop_back();
    trim(f);
  }
  return f;
}

int sign(const Rational& x) { return sgn(x); }

}  // namespace

int oracle_positive_roots(const Ellipsoid& ea, const Ellipsoid& eb) {
  const Poly f = characteristic(world_quadric(ea), world_quadric(eb));
  if (f.size() != 5 || f[0] == 0) throw std::logic_error("oracle: degenerate characteristic quartic");
  std::vector<Poly> seq{f};
  Poly d;
  for (size_t k = 1; k < f.size(); ++k) d.push_back(Rational(static_cast<long>(k)) * f[k]);
  seq.push_back(d);
  while (true) {
    Poly r = remainder(seq[seq.size() - 2], seq.back());
    if (r.empty()) break;
    for (Rational& c : r) c = -c;
    seq.push_back(r);
  }
  int v0 = 0, vinf = 0, last0 = 0, lastinf = 0;
  for (const Poly& p : seq) {
    const int s0 = sign(p.front()), sinf = sign(p.back());
    if (s0 != 0) {
      if (last0 != 0 && s0 != last0) ++v0;
      last0 = s0;
    }
    if (lastinf != 0 && sinf != lastinf) ++vinf;
    lastinf = sinf;
  }
  return v0 - vinf;
}

Relation oracle_relation(const Ellipsoid& a, const Ellipsoid& b) {
  switch (oracle_positive_roots(a, b)) {
    case 0: return Relation::Overlapping;
    case 1: return Relation::Touching;
    case 2: return Relation::Separated;
    default: throw std::logic_error("oracle: impossible positive root count");
  }
}

}  // namespace ovoid::testkit
