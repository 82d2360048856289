#include "testkit/oracle.h"

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ovoid::testkit {
namespace {

using Integer = mpz_class;
using Poly = std::vector<Integer>;  // low to high
using Matrix4 = std::array<std::array<Integer, 4>, 4>;

// The exponent e such that x·2^-e is an integer (x a finite double).
long integer_exponent(double x) {
  if (x == 0) return 0;
  int e = 0;
  std::frexp(x, &e);
  return e - 53;
}

Integer scaled_integer(double x, long shift) {  // x·2^shift, exactly an integer by construction
  mpq_class q(x);
  if (shift >= 0) {
    mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(shift));
  } else {
    mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-shift));
  }
  if (q.get_den() != 1) throw std::logic_error("oracle: scaling did not give an integer");
  return q.get_num();
}

// Both ellipsoids with every length (centres, semi-axes) multiplied by 2^length_shift and every
// quaternion by 2^quaternion_shift, all integers: the relation is unchanged (a common scaling, and
// R(q)/|q|² does not depend on |q|). The scaled quadric n²(r0 r1 r2)² A is then an integer matrix:
//   Q̃ = P diag((r1 r2)², (r0 r2)², (r0 r1)²) P^T,  Ã = [Q̃, -Q̃c; -c^T Q̃, c^T Q̃ c - n²(r0 r1 r2)²],
// with P = |q|² R(q) the rotation polynomial. (Positive multiples of A and B keep the roots'
// signs and multiplicities.)
Matrix4 integer_quadric(const Ellipsoid& e, long length_shift, long quaternion_shift) {
  const Eigen::Quaterniond& q = e.orientation();
  const Integer w = scaled_integer(q.w(), quaternion_shift),
                x = scaled_integer(q.x(), quaternion_shift),
                y = scaled_integer(q.y(), quaternion_shift),
                z = scaled_integer(q.z(), quaternion_shift);
  const Integer n = w * w + x * x + y * y + z * z;
  Integer p[3][3];
  p[0][0] = w * w + x * x - y * y - z * z;
  p[1][1] = w * w - x * x + y * y - z * z;
  p[2][2] = w * w - x * x - y * y + z * z;
  p[0][1] = 2 * (x * y - w * z);
  p[1][0] = 2 * (x * y + w * z);
  p[0][2] = 2 * (x * z + w * y);
  p[2][0] = 2 * (x * z - w * y);
  p[1][2] = 2 * (y * z - w * x);
  p[2][1] = 2 * (y * z + w * x);
  Integer r[3], c[3];
  for (int k = 0; k < 3; ++k) {
    r[k] = scaled_integer(e.radii()(k), length_shift);
    c[k] = scaled_integer(e.center()(k), length_shift);
  }
  const Integer weight[3] = {r[1] * r[1] * r[2] * r[2], r[0] * r[0] * r[2] * r[2],
                             r[0] * r[0] * r[1] * r[1]};
  Integer qm[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      qm[i][j] = 0;
      for (int k = 0; k < 3; ++k) qm[i][j] += p[i][k] * weight[k] * p[j][k];
    }
  }
  Matrix4 a;
  Integer cqc = 0;
  for (int i = 0; i < 3; ++i) {
    Integer qc = 0;
    for (int j = 0; j < 3; ++j) {
      a[i][j] = qm[i][j];
      qc += qm[i][j] * c[j];
    }
    a[i][3] = -qc;
    a[3][i] = -qc;
    cqc += c[i] * qc;
  }
  const Integer volume = r[0] * r[1] * r[2];
  a[3][3] = cqc - n * n * volume * volume;
  return a;
}

Poly multiply(const Poly& p, const Poly& q) {
  Poly r(p.size() + q.size() - 1, Integer(0));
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
  Poly f(5, Integer(0));
  int perm[4] = {0, 1, 2, 3};
  auto parity = [](const int* p) {
    int inversions = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) inversions += p[i] > p[j];
    return inversions % 2 ? -1 : 1;
  };
  do {
    Poly term{Integer(1)};
    for (int i = 0; i < 4; ++i) term = multiply(term, Poly{b[i][perm[i]], a[i][perm[i]]});
    const int s = parity(perm);
    for (size_t k = 0; k < term.size(); ++k) {
      if (s > 0) {
        f[k] += term[k];
      } else {
        f[k] -= term[k];
      }
    }
  } while (std::next_permutation(perm, perm + 4));
  trim(f);
  return f;
}

// A positive multiple of the Euclidean remainder of f by g: f is multiplied by lc(g)² before each
// reduction step (a positive factor), so no division is needed.
Poly positive_remainder(Poly f, const Poly& g) {
  const Integer lead2 = g.back() * g.back();
  while (!f.empty() && f.size() >= g.size()) {
    const size_t shift = f.size() - g.size();
    const Integer top = f.back() * g.back();  // f·lc(g)² - (lc(f)·lc(g))·x^shift·g kills the top
    for (Integer& c : f) c *= lead2;
    for (size_t k = 0; k < g.size(); ++k) f[k + shift] -= top * g[k];
    trim(f);
  }
  return f;
}

}  // namespace

int oracle_positive_roots(const Ellipsoid& ea, const Ellipsoid& eb) {
  long length_shift = 0, quaternion_shift = 0;
  for (const Ellipsoid* e : {&ea, &eb}) {
    for (int k = 0; k < 3; ++k) {
      length_shift = std::max(
          {length_shift, -integer_exponent(e->radii()(k)), -integer_exponent(e->center()(k))});
    }
    for (double c :
         {e->orientation().w(), e->orientation().x(), e->orientation().y(), e->orientation().z()}) {
      quaternion_shift = std::max(quaternion_shift, -integer_exponent(c));
    }
  }
  const Poly f = characteristic(integer_quadric(ea, length_shift, quaternion_shift),
                                integer_quadric(eb, length_shift, quaternion_shift));
  if (f.size() != 5 || f[0] == 0)
    throw std::logic_error("oracle: degenerate characteristic quartic");
  std::vector<Poly> seq{f};
  Poly d;
  for (size_t k = 1; k < f.size(); ++k) d.push_back(Integer(static_cast<long>(k)) * f[k]);
  seq.push_back(d);
  while (true) {
    Poly r = positive_remainder(seq[seq.size() - 2], seq.back());
    if (r.empty()) break;
    for (Integer& c : r) c = -c;
    Integer g = 0;  // divide out the content (positive) to keep the numbers small
    for (const Integer& c : r) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
    for (Integer& c : r) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), g.get_mpz_t());
    seq.push_back(r);
  }
  int v0 = 0, vinf = 0, last0 = 0, lastinf = 0;
  for (const Poly& p : seq) {
    const int s0 = sgn(p.front()), sinf = sgn(p.back());
    if (s0 != 0) {
      if (last0 != 0 && s0 != last0) ++v0;
      last0 = s0;
    }
    if (lastinf != 0 && sinf != lastinf) ++vinf;
    lastinf = sinf;
  }
  return v0 - vinf;
}

std::string oracle_stamp() {
  return std::string(__DATE__) + " " + __TIME__;
}

Relation oracle_relation(const Ellipsoid& a, const Ellipsoid& b) {
  switch (oracle_positive_roots(a, b)) {
    case 0:
      return Relation::Overlapping;
    case 1:
      return Relation::Touching;
    case 2:
      return Relation::Separated;
    default:
      throw std::logic_error("oracle: impossible positive root count");
  }
}

}  // namespace ovoid::testkit
