// The characteristic quartic f(λ) = det(λA + B) of two ellipsoids, built two ways.
//
// Wang, Wang & Kim (CAGD 18 (2001)) and the thesis (§4.1) classify a pair by the roots of f. This
// header gives the thesis's two constructions:
// - cofactor_quartic: the 4x4 quadrics A and B in world coordinates and det(λA + B) expanded by
//   the 2x2 minors of rows {0,1} and {2,3} (Laplace), each minor a quadratic in λ (thesis §4.1.2,
//   "reusing terms in cofactors"). Its coefficients are those of det(λA + B) itself.
// - rearranged_quartic: in A's frame, where A is the unit sphere (thesis §4.1.3). With
//   u = D_A^-1 R_A^T (x - c_A), B is { u : |G u + h| <= κ }, and with J = diag(1, 1, 1, -1)
//     det(λJ + B') = -det(λI + J B'),  B' = T^T J T,  T = [G h; 0 κ],
//   so f is a negative multiple of the monic p(λ) = det(λI + M), M = J B' = [S w; -w^T -γ],
//   S = G^T G, w = G^T h, γ = |h|^2 - κ^2. Expanding the principal minors of M (e_k = sum of the
//   k x k principal minors) using the structure gives
//     e1 = tr S - γ
//     e2 = E2(S) - γ tr S + |w|^2                     (E2 = sum of 2x2 principal minors)
//     e3 = det S - γ E2(S) + tr S |w|^2 - w^T S w
//     e4 = det M = κ^2 det(G)^2
//   and p(λ) = λ^4 + e1 λ^3 + e2 λ^2 + e3 λ + e4. The roots of p are those of f, scaled by a
//   positive constant where κ != 1; positivity and multiplicity, all that Theorem 1 needs, are
//   kept. This uses far fewer operations than a general 4x4 characteristic polynomial (the thesis's
//   count is 204 multiplications; here about 110).
//
// The rearranged construction is generic in the scalar type: double (the thesis variant), the
// filtered types of core/filtered.h (the certified fast path), Bounded<DoubleDouble> (the wider
// level, core/bounded.h) and core/exact.h's Dyadic (the exact path) all run the same code, so they
// agree by construction up to rounding.
#pragma once

#include "core/constant.h"
#include "core/ellipsoid.h"
#include "core/filtered.h"

namespace ovoid {

/// c[0] + c[1] λ + c[2] λ^2 + c[3] λ^3 + c[4] λ^4.
template <class T>
struct Quartic {
  T c[5];
};

/// B in the frame where A is the unit sphere at the origin: B = { u : |G u + h|^2 <= kappa2 }.
template <class T>
struct PairFrame {
  T g[3][3];
  T h[3];
  T kappa2;
};

/// The monic p(λ) = det(λI + J B') of the frame (see above). c[4] = 1 exactly and
/// c[0] = κ^2 det(G)^2 > 0 in exact arithmetic.
template <class T>
Quartic<T> rearranged_from_frame(const PairFrame<T>& f) {
  T s[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      s[i][j] = f.g[0][i] * f.g[0][j] + f.g[1][i] * f.g[1][j] + f.g[2][i] * f.g[2][j];
      s[j][i] = s[i][j];
    }
  }
  T w[3];
  for (int i = 0; i < 3; ++i) w[i] = f.g[0][i] * f.h[0] + f.g[1][i] * f.h[1] + f.g[2][i] * f.h[2];
  const T gamma = f.h[0] * f.h[0] + f.h[1] * f.h[1] + f.h[2] * f.h[2] - f.kappa2;
  const T trace = s[0][0] + s[1][1] + s[2][2];
  const T e2s = (s[0][0] * s[1][1] - s[0][1] * s[0][1]) + (s[0][0] * s[2][2] - s[0][2] * s[0][2]) +
                (s[1][1] * s[2][2] - s[1][2] * s[1][2]);
  const T m0 = f.g[1][1] * f.g[2][2] - f.g[1][2] * f.g[2][1];
  const T m1 = f.g[1][0] * f.g[2][2] - f.g[1][2] * f.g[2][0];
  const T m2 = f.g[1][0] * f.g[2][1] - f.g[1][1] * f.g[2][0];
  const T det_g = f.g[0][0] * m0 - f.g[0][1] * m1 + f.g[0][2] * m2;
  const T det_s = det_g * det_g;
  const T ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  const T cross = s[0][1] * w[0] * w[1] + s[0][2] * w[0] * w[2] + s[1][2] * w[1] * w[2];
  const T wsw =
      s[0][0] * w[0] * w[0] + s[1][1] * w[1] * w[1] + s[2][2] * w[2] * w[2] + cross + cross;
  Quartic<T> p;
  p.c[4] = Constant<T>::of(1);
  p.c[3] = trace - gamma;
  p.c[2] = e2s - gamma * trace + ww;
  p.c[1] = det_s - gamma * e2s + trace * ww - wsw;
  p.c[0] = f.kappa2 * det_s;
  return p;
}

/// A's-frame data in double: G = (D_B^-1 R_B^T)(R_A D_A), h = (D_B^-1 R_B^T)(c_A - c_B), κ = 1.
PairFrame<double> pair_frame(const Ellipsoid& a, const Ellipsoid& b);

/// The monic rearranged quartic in filtered double arithmetic: every coefficient with its
/// certified error bound (core/filtered.h), from the Ellipsoids' stored rounded data and their
/// proven bounds. Costs about twice the plain double construction.
Quartic<Filtered<double>> filtered_quartic(const Ellipsoid& a, const Ellipsoid& b);

/// The inputs of the division-free frame, scaled by powers of two where that is exact: each
/// quaternion so that its largest component is in [0.5, 1) (R(q)/|q|² is unchanged), and all
/// lengths (centres and semi-axes of both) so that the largest semi-axis is in [0.5, 1) (the
/// relation is unchanged). A scaling that would lose a bit is not applied.
struct FrameInputs {
  double qa[4], qb[4];  // w x y z
  double ra[3], rb[3];
  double ca[3], cb[3];
};
FrameInputs frame_inputs(const Ellipsoid& a, const Ellipsoid& b);

/// B in A's frame without any division, for exact or multi-word scalar types T:
///   G̃ = D̃_B P_B^T P_A D_A,  h̃ = n_A D̃_B P_B^T (c_A - c_B),  κ = b0 b1 b2 n_A n_B,
/// with P(q) = |q|² R(q) the polynomial rotation matrix, n = |q|² and D̃_B = diag(b1 b2, b0 b2,
/// b0 b1): G = G̃/κ and h = h̃/κ exactly, so B = { u : |G̃ u + h̃|² <= κ² }. `from` converts a
/// double exactly into T; every later operation is +, - or ×.
template <class T, class FromDouble>
PairFrame<T> division_free_frame(const FrameInputs& in, FromDouble from) {
  auto rotation = [&](const double* q, T p[3][3], T& n) {
    const T w = from(q[0]), x = from(q[1]), y = from(q[2]), z = from(q[3]);
    const T ww = w * w, xx = x * x, yy = y * y, zz = z * z, two = from(2.0);
    n = ww + xx + yy + zz;
    p[0][0] = ww + xx - yy - zz;
    p[1][1] = ww - xx + yy - zz;
    p[2][2] = ww - xx - yy + zz;
    p[0][1] = two * (x * y - w * z);
    p[1][0] = two * (x * y + w * z);
    p[0][2] = two * (x * z + w * y);
    p[2][0] = two * (x * z - w * y);
    p[1][2] = two * (y * z - w * x);
    p[2][1] = two * (y * z + w * x);
  };
  T pa[3][3], pb[3][3], na, nb;
  rotation(in.qa, pa, na);
  rotation(in.qb, pb, nb);
  const T ra[3] = {from(in.ra[0]), from(in.ra[1]), from(in.ra[2])};
  const T rb[3] = {from(in.rb[0]), from(in.rb[1]), from(in.rb[2])};
  const T db[3] = {rb[1] * rb[2], rb[0] * rb[2], rb[0] * rb[1]};
  T dc[3];
  for (int i = 0; i < 3; ++i) dc[i] = from(in.ca[i]) - from(in.cb[i]);
  PairFrame<T> f;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const T k = pb[0][i] * pa[0][j] + pb[1][i] * pa[1][j] + pb[2][i] * pa[2][j];
      f.g[i][j] = db[i] * k * ra[j];
    }
    f.h[i] = db[i] * (pb[0][i] * dc[0] + pb[1][i] * dc[1] + pb[2][i] * dc[2]) * na;
  }
  const T kappa = rb[0] * rb[1] * rb[2] * na * nb;
  f.kappa2 = kappa * kappa;
  return f;
}

/// Thesis §4.1.3: the monic p(λ) with the roots of det(λA + B), in A's frame, in double.
Quartic<double> rearranged_quartic(const Ellipsoid& a, const Ellipsoid& b);

/// Thesis §4.1.2: the coefficients of det(λA + B) in world coordinates, in double, expanded by
/// 2x2 minors. c[4] = det A < 0 and c[0] = det B < 0 in exact arithmetic.
Quartic<double> cofactor_quartic(const Ellipsoid& a, const Ellipsoid& b);

/// det(λA + B) for any two 4x4 matrices (the cofactor expansion, exposed for tests).
Quartic<double> pencil_determinant(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b);

}  // namespace ovoid
