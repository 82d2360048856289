#include "core/contact.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/tolerances.h"

namespace ovoid {

Contact contact(const Ellipsoid& a, const Ellipsoid& b) {
  // A's frame: u = D_A^-1 R_A^T (x - c_A). There Σ_A = I, Σ_B = L L^T with L = D_A^-1 R_A^T R_B
  // D_B, and r = D_A^-1 R_A^T (c_B - c_A).
  const Eigen::Matrix3d l = a.inverse_scaled_axes() * b.scaled_axes();
  const Eigen::Matrix3d sigma_b = l * l.transpose();
  const Eigen::Vector3d r = a.inverse_scaled_axes() * (b.center() - a.center());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(sigma_b);
  const Eigen::Vector3d mu = eigen.eigenvalues().cwiseMax(1e-300);
  const Eigen::Vector3d rr = (eigen.eigenvectors().transpose() * r).cwiseAbs2();

  Contact result;
  result.iterations = 0;
  result.converged = true;

  // F'(λ) = Σ rr_i N_i / den_i², N = 1 - 2λ - λ²(μ - 1), den = 1 - λ + λμ;
  // F''(λ) = Σ rr_i (N' den - 2 N (μ - 1)) / den³, N' = -2 - 2λ(μ - 1).
  auto derivatives = [&](double t, double& d1, double& d2) {
    d1 = 0;
    d2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double m1 = mu(i) - 1;
      const double den = 1 - t + t * mu(i);
      const double n = 1 - 2 * t - t * t * m1;
      const double dn = -2 - 2 * t * m1;
      d1 += rr(i) * n / (den * den);
      d2 += rr(i) * (dn * den - 2 * n * m1) / (den * den * den);
    }
  };
  auto value = [&](double t) {
    double f = 0;
    for (int i = 0; i < 3; ++i) f += rr(i) * t * (1 - t) / (1 - t + t * mu(i));
    return f;
  };

  double lo = 0, hi = 1, t = 0.5;
  if (rr.sum() > 0) {
    // Start from the sphere solution λ = 1/(1 + k), k = √(mean μ): exact for two spheres.
    t = 1 / (1 + std::sqrt(mu.mean()));
    bool done = false;
    while (!done) {
      if (result.iterations == kContactMaxIterations) {
        result.converged = false;
        break;
      }
      ++result.iterations;
      double d1 = 0, d2 = 0;
      derivatives(t, d1, d2);
      if (d1 == 0) break;
      if (d1 > 0) {
        lo = t;
      } else {
        hi = t;
      }
      double next = d2 < 0 ? t - d1 / d2 : 0.5 * (lo + hi);
      if (d2 < 0 && std::fabs(next - t) <= kContactLambdaTolerance) {
        // Converged: a step this small may round onto the bracket's end t itself (the iterates
        // approach from one side), which is no reason to restart by bisection.
        if (next > lo && next < hi) t = next;
        break;
      }
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      done = std::fabs(next - t) <= kContactLambdaTolerance || hi - lo <= kContactLambdaTolerance;
      t = next;
    }
  }
  result.lambda = t;
  result.scale = std::sqrt(std::max(0.0, value(t)));

  // n_u = C^-1 r (A's frame), contact point x_u = (1 - λ) n_u; normals map by R_A D_A^-1.
  Eigen::Vector3d inv_c;
  for (int i = 0; i < 3; ++i) inv_c(i) = 1 / (1 - t + t * mu(i));
  const Eigen::Vector3d n_u =
      eigen.eigenvectors() * inv_c.asDiagonal() * (eigen.eigenvectors().transpose() * r);
  Eigen::Vector3d normal = a.inverse_scaled_axes().transpose() * n_u;
  if (normal.norm() > 0) {
    normal.normalize();
  } else {
    normal = a.rotation().col(0);  // concentric: every direction is as good
  }
  result.point = a.center() + a.scaled_axes() * ((1 - t) * n_u);
  result.normal = normal;
  const double reach_a = (a.scaled_axes().transpose() * normal).norm();
  const double reach_b = (b.scaled_axes().transpose() * normal).norm();
  result.depth = (1 - result.scale) * (reach_a + reach_b);
  result.plane = Plane{normal, normal.dot(result.point)};
  return result;
}

}  // namespace ovoid
