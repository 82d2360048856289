#include "core/ellipsoid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/constant.h"
#include "core/error.h"

namespace ovoid {
namespace {

std::string format_vector(const double* v, int n) {
  std::ostringstream out;
  out.precision(17);
  out << '(';
  for (int i = 0; i < n; ++i) out << (i ? ", " : "") << v[i];
  out << ')';
  return out.str();
}

}  // namespace

// The rotation R = P(q)/|q|^2 in F, with the error bound the certified classifier relies on.
//
// q is first scaled by a power of two so that its largest component lies in [0.5, 1); R(q)/|q|^2
// is invariant under any non-zero scaling, and a power of two is exact (a component that would
// underflow moves R by less than 2^-1070, far inside the bound below). Then n = w²+x²+y²+z² is in
// [0.25, 4) and, with γ_k = k u / (1 - k u) (Higham, "Accuracy and Stability of Numerical
// Algorithms", §3.1):
//   diagonal  P_ii = w² ± x² ± y² ± z²: a 4-term sum of products, error <= γ_4 n;
//   off-diagonal P_ij = 2(xy ∓ wz): error <= 2 γ_2 (|xy| + |wz|) <= γ_2 n;
//   n: error <= γ_4 n.
// Since R is orthogonal, |P_ij| <= n, and
//   |fl(P̂/n̂) - P/n| <= u |P̂/n̂| + (|P̂ - P| n + |P| |n̂ - n|) / (n n̂) <= u(1 + 2γ_4) + 2γ_4/(1 - γ_4),
// about 9u. The stored bound is 16u (kRotationEntryError), and |R̂_ij| <= 1 + 9u.
template <class F>
void rotation_from_quaternion(const Eigen::Quaterniond& q, F r[3][3]) {
  double largest =
      std::max({std::fabs(q.w()), std::fabs(q.x()), std::fabs(q.y()), std::fabs(q.z())});
  int exponent = 0;
  std::frexp(largest, &exponent);
  const F w = static_cast<F>(std::ldexp(q.w(), -exponent));
  const F x = static_cast<F>(std::ldexp(q.x(), -exponent));
  const F y = static_cast<F>(std::ldexp(q.y(), -exponent));
  const F z = static_cast<F>(std::ldexp(q.z(), -exponent));
  const F ww = w * w, xx = x * x, yy = y * y, zz = z * z;
  const F n = ww + xx + yy + zz;
  r[0][0] = (ww + xx - yy - zz) / n;
  r[1][1] = (ww - xx + yy - zz) / n;
  r[2][2] = (ww - xx - yy + zz) / n;
  r[0][1] = 2 * (x * y - w * z) / n;
  r[1][0] = 2 * (x * y + w * z) / n;
  r[0][2] = 2 * (x * z + w * y) / n;
  r[2][0] = 2 * (x * z - w * y) / n;
  r[1][2] = 2 * (y * z - w * x) / n;
  r[2][1] = 2 * (y * z + w * x) / n;
}

template void rotation_from_quaternion<double>(const Eigen::Quaterniond&, double[3][3]);

Ellipsoid::Ellipsoid(const Eigen::Vector3d& center, const Eigen::Quaterniond& orientation,
                     const Eigen::Vector3d& radii)
    : center_(center), radii_(radii), orientation_(orientation) {
  if (!center.allFinite()) {
    throw InputError("ellipsoid: centre must be finite (got " + format_vector(center.data(), 3) +
                     ")");
  }
  const double qv[4] = {orientation.w(), orientation.x(), orientation.y(), orientation.z()};
  if (!orientation.coeffs().allFinite()) {
    throw InputError("ellipsoid: quaternion must be finite (got w x y z = " + format_vector(qv, 4) +
                     ")");
  }
  if (orientation.coeffs().isZero(0.0)) {
    throw InputError(
        "ellipsoid: quaternion must not be zero (got w x y z = " + format_vector(qv, 4) + ")");
  }
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(radii(i)) && radii(i) > 0.0)) {
      throw InputError("ellipsoid: semi-axes must be finite and > 0 (got " +
                       format_vector(radii.data(), 3) + ")");
    }
  }

  double r[3][3];
  rotation_from_quaternion<double>(orientation, r);
  for (int i = 0; i < 3; ++i) {
    inverse_radii_(i) = 1.0 / radii(i);
    for (int j = 0; j < 3; ++j) rotation_(i, j) = r[i][j];
  }
  // (R D)_ij = fl(R̂_ij r_j): |error| <= 16u r_j + u (1 + 9u) r_j <= 18u r_j.
  // (D^-1 R^T)_ij = fl(R̂_ji fl(1/r_i)): |error| <= 16u/r_i + (1+9u) u/r_i + u(1+10u)/r_i
  //   <= 18.1u / r_i <= 20u fl(1/r_i).
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      scaled_axes_(i, j) = rotation_(i, j) * radii(j);
      inverse_scaled_axes_(i, j) = rotation_(j, i) * inverse_radii_(i);
    }
  }
  max_radius_ = radii.maxCoeff();
  min_radius_ = radii.minCoeff();

  // Box half extents. With ŝ_ij = (R D)_ij within 18u r_max of exact, the exact half extent is at
  // most |ŝ_i| + √3·18u r_max; the computed norm is at least |ŝ_i|(1 - 3u). Storing
  // ĥ (1 + 8u) + 32u r_max (two further roundings) therefore bounds the exact extent from above.
  for (int i = 0; i < 3; ++i) {
    const double s0 = scaled_axes_(i, 0), s1 = scaled_axes_(i, 1), s2 = scaled_axes_(i, 2);
    const double h = std::sqrt(s0 * s0 + s1 * s1 + s2 * s2);
    box_half_(i) = h * (1.0 + 8 * kUnitRoundoff) + 32 * kUnitRoundoff * max_radius_;
  }
}

namespace {

/// At most the float below x (std::nextafter(x, -inf)) and at least the float above it, without
/// libm's call: x ∓ (|x| 2^-52 + the least subnormal). For normal x, |x| 2^-52 is at least one
/// ulp of x, so the exact difference is at or beyond the neighbouring float and rounding to
/// nearest cannot come back past it; for x zero or subnormal the least subnormal is one ulp (and
/// the arithmetic exact).
double below(double x) {
  return x - (std::abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min());
}
double above(double x) {
  return x + (std::abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min());
}

}  // namespace

Aabb Ellipsoid::aabb() const {
  Aabb box;
  for (int i = 0; i < 3; ++i) {
    box.min(i) = below(center_(i) - box_half_(i));
    box.max(i) = above(center_(i) + box_half_(i));
  }
  return box;
}

Eigen::Matrix4d Ellipsoid::quadric() const {
  const Eigen::Matrix3d q = inverse_scaled_axes_.transpose() * inverse_scaled_axes_;
  const Eigen::Vector3d qc = q * center_;
  Eigen::Matrix4d a;
  a.topLeftCorner<3, 3>() = q;
  a.topRightCorner<3, 1>() = -qc;
  a.bottomLeftCorner<1, 3>() = -qc.transpose();
  a(3, 3) = center_.dot(qc) - 1.0;
  return a;
}

double Ellipsoid::volume() const {
  return 4.0 / 3.0 * kPi * radii_(0) * radii_(1) * radii_(2);
}

double Ellipsoid::support(const Eigen::Vector3d& n) const {
  return n.dot(center_) + (scaled_axes_.transpose() * n).norm();
}

double Ellipsoid::level(const Eigen::Vector3d& x) const {
  return (inverse_scaled_axes_ * (x - center_)).squaredNorm();
}

}  // namespace ovoid
