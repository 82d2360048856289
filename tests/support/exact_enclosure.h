// The exact test of "point inside ellipsoid", by the definition of core/ellipsoid.h, in rational
// arithmetic (GMP mpq_class): x is inside E = (c, q, r) iff |D^-1 R^T (x - c)| <= 1 with
// R = P(q) / |q|^2. Multiplying by n^2 = |q|^4 and by r0^2 r1^2 r2^2 (both positive), the test is
//   Σ_i (P^T d)_i^2 Π_{j != i} r_j^2 <= n^2 Π_j r_j^2,  d = x - c,
// every term an exact rational function of the doubles as written. Shares no code with core/.
#pragma once

#include <gmpxx.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/ellipsoid.h"

namespace ovoid::test {

class ExactEllipsoid {
 public:
  explicit ExactEllipsoid(const Ellipsoid& e) {
    const mpq_class w = e.orientation().w(), x = e.orientation().x(), y = e.orientation().y(),
                    z = e.orientation().z();
    // P(q): the rotation-matrix polynomial, R = P / |q|^2 (columns are the axes).
    p_[0][0] = w * w + x * x - y * y - z * z;
    p_[0][1] = 2 * (x * y - w * z);
    p_[0][2] = 2 * (x * z + w * y);
    p_[1][0] = 2 * (x * y + w * z);
    p_[1][1] = w * w - x * x + y * y - z * z;
    p_[1][2] = 2 * (y * z - w * x);
    p_[2][0] = 2 * (x * z - w * y);
    p_[2][1] = 2 * (y * z + w * x);
    p_[2][2] = w * w - x * x - y * y + z * z;
    const mpq_class n = w * w + x * x + y * y + z * z;
    std::array<mpq_class, 3> r2;
    for (int i = 0; i < 3; ++i) {
      const mpq_class r = e.radii()(i);
      r2[i] = r * r;
      c_[i] = e.center()(i);
    }
    for (int i = 0; i < 3; ++i) weight_[i] = r2[(i + 1) % 3] * r2[(i + 2) % 3];
    bound_ = n * n * r2[0] * r2[1] * r2[2];
  }

  /// True iff x is inside or on the ellipsoid, exactly.
  bool contains(const Eigen::Vector3d& point) const {
    std::array<mpq_class, 3> d;
    for (int k = 0; k < 3; ++k) d[k] = mpq_class(point(k)) - c_[k];
    mpq_class sum = 0;
    for (int i = 0; i < 3; ++i) {
      const mpq_class t = p_[0][i] * d[0] + p_[1][i] * d[1] + p_[2][i] * d[2];  // (P^T d)_i
      sum += t * t * weight_[i];
    }
    return sum <= bound_;
  }

  /// The entry (i, j) of P(q), for a consistency check against Ellipsoid::rotation().
  double p(int i, int j) const { return p_[i][j].get_d(); }

 private:
  mpq_class p_[3][3];
  std::array<mpq_class, 3> c_, weight_;
  mpq_class bound_;
};

/// Number of points outside e, exactly.
inline int count_outside_exactly(const Ellipsoid& e, const std::vector<Eigen::Vector3d>& points) {
  const ExactEllipsoid exact(e);
  int outside = 0;
  for (const Eigen::Vector3d& p : points) outside += exact.contains(p) ? 0 : 1;
  return outside;
}

}  // namespace ovoid::test
