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
//   positive constant where κ != 1; positivity and multiplicity, all that Theorem 1 needs, are kept.
//   This uses far fewer operations than a general 4x4 characteristic polynomial (the thesis's
//   count is 204 multiplications; here about 110).
//
// The rearranged construction is generic in the scalar type: double (the thesis variant), the
// filtered types of core/filtered.h (the certified fast path) and core/exact.h's Dyadic (the exact
// path) all run the same code, so the three agree by construction up to rounding.
#pragma once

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

/// Integer constants in a scalar type (exact for every type used here).
template <class T>
struct Constant {
  static T of(int k) { return T(k); }
};
template <class F>
struct Constant<Filtered<F>> {
  static Filtered<F> of(int k) { return Filtered<F>::exact(F(k)); }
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
  const T wsw = s[0][0] * w[0] * w[0] + s[1][1] * w[1] * w[1] + s[2][2] * w[2] * w[2] + cross + cross;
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

/// The same in filtered double arithmetic, every entry with its certified error bound.
PairFrame<Filtered<double>> filtered_pair_frame(const Ellipsoid& a, const Ellipsoid& b);

/// The same in filtered long double arithmetic (64-bit significand), the rotations recomputed
/// from the quaternions in long double. Meaningful only where long double is wider than double
/// (see long_double_is_extended in core/classify.h).
PairFrame<Filtered<long double>> extended_pair_frame(const Ellipsoid& a, const Ellipsoid& b);

/// Thesis §4.1.3: the monic p(λ) with the roots of det(λA + B), in A's frame, in double.
Quartic<double> rearranged_quartic(const Ellipsoid& a, const Ellipsoid& b);

/// Thesis §4.1.2: the coefficients of det(λA + B) in world coordinates, in double, expanded by
/// 2x2 minors. c[4] = det A < 0 and c[0] = det B < 0 in exact arithmetic.
Quartic<double> cofactor_quartic(const Ellipsoid& a, const Ellipsoid& b);

/// det(λA + B) for any two 4x4 matrices (the cofactor expansion, exposed for tests).
Quartic<double> pencil_determinant(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b);

}  // namespace ovoid
