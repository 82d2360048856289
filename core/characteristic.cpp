#include "core/characteristic.h"

#include <algorithm>
#include <cmath>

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
    for (int j = 0; j < 3; ++j)
      f.g[i][j] = w[i][0] * s[0][j] + w[i][1] * s[1][j] + w[i][2] * s[2][j];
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

namespace {

// The filtered inputs from an Ellipsoid's stored data: W_B = D_B^-1 R_B^T within 20u fl(1/r_i),
// S_A = R_A D_A within 18u r_j (ellipsoid.cpp), centre differences rounded once.
template <class T, class Entry>
PairFrame<T> stored_frame(const Ellipsoid& a, const Ellipsoid& b, Entry entry) {
  const Eigen::Matrix3d& wb = b.inverse_scaled_axes();
  const Eigen::Matrix3d& sa = a.scaled_axes();
  const Eigen::Vector3d& inv_rb = b.inverse_radii();
  const Eigen::Vector3d& ra = a.radii();
  return frame_from<T>(
      [&](int i, int j) {
        return entry(wb(i, j), inv_rb(i) * kMagnitudeSlack, kInverseScaledAxisError);
      },
      [&](int i, int j) { return entry(sa(i, j), ra(j) * kMagnitudeSlack, kScaledAxisError); },
      [&](int i) { return T::exact_difference(a.center()(i), b.center()(i)); });
}

// The error coefficients d of the five filtered coefficients: data-independent (core/filtered.h),
// so computed once, from the same expression evaluated on placeholder inputs that carry the input
// coefficients of stored_frame.
const Quartic<Filtered<double>>& filtered_coefficient_shapes() {
  static const Quartic<Filtered<double>> shapes = [] {
    Ellipsoid unit(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1, 0, 0, 0),
                   Eigen::Vector3d(1, 1, 1));
    return rearranged_from_frame(
        stored_frame<Filtered<double>>(unit, unit, [](double v, double m, double d) {
          return Filtered<double>{v, m, d};
        }));
  }();
  return shapes;
}

}  // namespace

Quartic<Filtered<double>> filtered_quartic(const Ellipsoid& a, const Ellipsoid& b) {
  const Quartic<Filtered<double>>& shapes = filtered_coefficient_shapes();
  const Quartic<Tracked<double>> q =
      rearranged_from_frame(stored_frame<Tracked<double>>(a, b, [](double v, double m, double) {
        return Tracked<double>{v, m};
      }));
  Quartic<Filtered<double>> f;
  for (int k = 0; k < 5; ++k) f.c[k] = Filtered<double>{q.c[k].v, q.c[k].m, shapes.c[k].d};
  return f;
}

namespace {

// Scales the doubles by 2^-k when every one of them survives the scaling exactly.
void scale_exactly(double* values, int n, int k) {
  for (int i = 0; i < n; ++i) {
    if (std::ldexp(std::ldexp(values[i], -k), k) != values[i]) return;
  }
  for (int i = 0; i < n; ++i) values[i] = std::ldexp(values[i], -k);
}

int exponent_of(double largest) {
  int e = 0;
  std::frexp(largest, &e);
  return e;
}

}  // namespace

FrameInputs frame_inputs(const Ellipsoid& a, const Ellipsoid& b) {
  FrameInputs in;
  const Eigen::Quaterniond* qs[2] = {&a.orientation(), &b.orientation()};
  double* qd[2] = {in.qa, in.qb};
  for (int e = 0; e < 2; ++e) {
    qd[e][0] = qs[e]->w();
    qd[e][1] = qs[e]->x();
    qd[e][2] = qs[e]->y();
    qd[e][3] = qs[e]->z();
    double largest = 0;
    for (int i = 0; i < 4; ++i) largest = std::max(largest, std::fabs(qd[e][i]));
    scale_exactly(qd[e], 4, exponent_of(largest));
  }
  double lengths[12];
  for (int i = 0; i < 3; ++i) {
    lengths[i] = a.radii()(i);
    lengths[3 + i] = b.radii()(i);
    lengths[6 + i] = a.center()(i);
    lengths[9 + i] = b.center()(i);
  }
  scale_exactly(lengths, 12, exponent_of(std::max(a.max_radius(), b.max_radius())));
  for (int i = 0; i < 3; ++i) {
    in.ra[i] = lengths[i];
    in.rb[i] = lengths[3 + i];
    in.ca[i] = lengths[6 + i];
    in.cb[i] = lengths[9 + i];
  }
  return in;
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
    return Quadratic{
        a(r0, j) * a(r1, k) - a(r0, k) * a(r1, j),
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
