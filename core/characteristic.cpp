#include "core/characteristic.h"

namespace ovoid {
namespace {

// Filtered inputs from an Ellipsoid's stored, rounded per-ellipsoid data. The magnitudes are
// inflated by 2^-40 so that they bound |v| (|R̂_ij| <= 1 + 9u, see ellipsoid.cpp); the relative
// coefficients are the bounds proven in ellipsoid.cpp.
constexpr double kMagnitudeSlack = 1.0 + 0x1p-40;

template <class T, class MakeW, class MakeS, class MakeDiff>
PairFrame<T> frame_from(MakeW w_b, MakeS s_a, MakeDiff diff) {
  // G = W_B S_A with W_B = D_B^-1 R_B^T and S_A = R_A D_A; h = W_B (c_A - c_B).
  T w[3][3], s[3][3], dc[3];
  for (int i = 0; i < 3; ++i) {
    dc[i] = diff(i);
    for (int j = 0; j < 3; ++j) {
      w[i][j] = w_b(i, j);
      s[i][j] = s_a(i, j);
    }
  }
  PairFrame<T> f;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) f.g[i][j] = w[i][0] * s[0][j] + w[i][1] * s[1][j] + w[i][2] * s[2][j];
    f.h[i] = w[i][0] * dc[0] + w[i][1] * dc[1] + w[i][2] * dc[2];
  }
  f.kappa2 = Constant<T>::of(1);
  return f;
}

}  // namespace

PairFrame<double> pair_frame(const Ellipsoid& a, const Ellipsoid& b) {
  const Eigen::Matrix3d& wb = b.inverse_scaled_axes();
  const Eigen::Matrix3d& sa = a.scaled_axes();
  return frame_from<double>([&](int i, int j) { return wb(i, j); },
                            [&](int i, int j) { return sa(i, j); },
                            [&](int i) { return a.center()(i) - b.center()(i); });
}

PairFrame<Filtered<double>> filtered_pair_frame(const Ellipsoid& a, const Ellipsoid& b) {
  using FD = Filtered<double>;
  const Eigen::Matrix3d& wb = b.inverse_scaled_axes();
  const Eigen::Matrix3d& sa = a.scaled_axes();
  const Eigen::Vector3d& inv_rb = b.inverse_radii();
  const Eigen::Vector3d& ra = a.radii();
  return frame_from<FD>(
      [&](int i, int j) { return FD{wb(i, j), inv_rb(i) * kMagnitudeSlack, kInverseScaledAxisError}; },
      [&](int i, int j) { return FD{sa(i, j), ra(j) * kMagnitudeSlack, kScaledAxisError}; },
      [&](int i) { return FD::exact_difference(a.center()(i), b.center()(i)); });
}

PairFrame<Filtered<long double>> extended_pair_frame(const Ellipsoid& a, const Ellipsoid& b) {
  using FL = Filtered<long double>;
  constexpr long double u = FL::unit();
  long double ra[3][3], rb[3][3];
  rotation_from_quaternion<long double>(a.orientation(), ra);
  rotation_from_quaternion<long double>(b.orientation(), rb);
  // Rotation entries within 16u of exact with |R̂| <= 1 + 9u (ellipsoid.cpp, in long double);
  // fl(1/r) within u(1/r) <= u(1+u) fl(1/r) of 1/r.
  auto rotation_entry = [](long double v) { return FL{v, 1.0L + 0x1p-40L, 16 * u}; };
  FL inv_rb[3], rad_a[3];
  for (int i = 0; i < 3; ++i) {
    const long double inv = 1.0L / static_cast<long double>(b.radii()(i));
    inv_rb[i] = FL{inv, inv, 2 * u};
    rad_a[i] = FL::exact(static_cast<long double>(a.radii()(i)));
  }
  return frame_from<FL>(
      [&](int i, int j) { return rotation_entry(rb[j][i]) * inv_rb[i]; },
      [&](int i, int j) { return rotation_entry(ra[i][j]) * rad_a[j]; },
      [&](int i) {
        return FL::exact_difference(static_cast<long double>(a.center()(i)),
                                    static_cast<long double>(b.center()(i)));
      });
}

Quartic<double> rearranged_quartic(const Ellipsoid& a, const Ellipsoid& b) {
  return rearranged_from_frame(pair_frame(a, b));
}

Quartic<double> pencil_determinant(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  // Laplace expansion along rows {0, 1}: det M = sum over column pairs (j, k) of
  // sign(j, k) * minor_{01}(j, k) * minor_{23}(complement). For M = λA + B every 2x2 minor is a
  // quadratic q2 λ^2 + q1 λ + q0; its three coefficients are the minor of A, the mixed term and
  // the minor of B (thesis §4.1.2: each shared 2x2 minor is computed once).
  struct Quadratic {
    double q2, q1, q0;
  };
  auto minor = [&](int r0, int r1, int j, int k) {
    return Quadratic{a(r0, j) * a(r1, k) - a(r0, k) * a(r1, j),
                     a(r0, j) * b(r1, k) + b(r0, j) * a(r1, k) - a(r0, k) * b(r1, j) - b(r0, k) * a(r1, j),
                     b(r0, j) * b(r1, k) - b(r0, k) * b(r1, j)};
  };
  static constexpr int kPairs[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                       {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  static constexpr double kSign[6] = {1, -1, 1, 1, -1, 1};
  Quartic<double> f{{0, 0, 0, 0, 0}};
  for (int p = 0; p < 6; ++p) {
    const Quadratic top = minor(0, 1, kPairs[p][0], kPairs[p][1]);
    const Quadratic bottom = minor(2, 3, kPairs[p][2], kPairs[p][3]);
    const double sgn = kSign[p];
    f.c[4] += sgn * (top.q2 * bottom.q2);
    f.c[3] += sgn * (top.q2 * bottom.q1 + top.q1 * bottom.q2);
    f.c[2] += sgn * (top.q2 * bottom.q0 + top.q1 * bottom.q1 + top.q0 * bottom.q2);
    f.c[1] += sgn * (top.q1 * bottom.q0 + top.q0 * bottom.q1);
    f.c[0] += sgn * (top.q0 * bottom.q0);
  }
  return f;
}

Quartic<double> cofactor_quartic(const Ellipsoid& a, const Ellipsoid& b) {
  return pencil_determinant(a.quadric(), b.quadric());
}

}  // namespace ovoid
