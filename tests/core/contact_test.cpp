// The Perram–Wertheim contact function: analytic for spheres; in general the contact point lies
// on both scaled surfaces with opposite normals, and the tangent plane separates separated pairs.
#include "core/contact.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/tolerances.h"
#include "tests/core/sets.h"

namespace ovoid {

TEST_CASE("the contact function is analytic for two spheres", "[contact]") {
  const double ra = GENERATE(0.5, 1.0, 3.0);
  const double rb = GENERATE(0.25, 2.0);
  const double d = GENERATE(0.5, 2.0, 4.0, 7.5);
  const Eigen::Vector3d dir = Eigen::Vector3d(1, -2, 0.5).normalized();
  const Ellipsoid a(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(0.2, 0.3, 0.1, 0.9),
                    Eigen::Vector3d::Constant(ra));
  const Ellipsoid b(a.center() + d * dir, Eigen::Quaterniond(1, 0, 0, 0),
                    Eigen::Vector3d::Constant(rb));
  const Contact c = contact(a, b);
  CAPTURE(ra, rb, d);
  CHECK(c.converged);
  CHECK(c.scale == Approx(d / (ra + rb)).epsilon(1e-13));
  CHECK(c.depth == Approx(ra + rb - d).margin(1e-12));
  CHECK((c.normal - dir).norm() < 1e-12);
  CHECK((c.point - (a.center() + dir * d * ra / (ra + rb))).norm() < 1e-12);
}

TEST_CASE("the contact point lies on both scaled surfaces with opposite normals", "[contact]") {
  int separated = 0;
  for (const testkit::LabelledPair& p : test::generic_pairs().pairs) {
    const Contact c = contact(p.a, p.b);
    REQUIRE(c.converged);
    REQUIRE(c.iterations <= kContactMaxIterations);
    const double s2 = c.scale * c.scale;
    REQUIRE(p.a.level(c.point) == Approx(s2).epsilon(1e-9));
    REQUIRE(p.b.level(c.point) == Approx(s2).epsilon(1e-9));
    // Gradients of the two level functions at the point: 2 W^T W (x - c).
    const Eigen::Vector3d ga = p.a.inverse_scaled_axes().transpose() *
                               (p.a.inverse_scaled_axes() * (c.point - p.a.center()));
    const Eigen::Vector3d gb = p.b.inverse_scaled_axes().transpose() *
                               (p.b.inverse_scaled_axes() * (c.point - p.b.center()));
    REQUIRE(ga.normalized().dot(c.normal) == Approx(1).epsilon(1e-9));
    REQUIRE(gb.normalized().dot(c.normal) == Approx(-1).epsilon(1e-9));
    if (c.scale > 1 + 1e-9) {
      // The tangent plane separates: a below, b above.
      REQUIRE(p.a.support(c.plane.normal) <= c.plane.offset + 1e-9);
      REQUIRE(-p.b.support(-c.plane.normal) >= c.plane.offset - 1e-9);
      ++separated;
    }
  }
  CHECK(separated > 4000);
}

TEST_CASE("concentric ellipsoids have contact scale zero", "[contact]") {
  const Ellipsoid a(Eigen::Vector3d(1, 1, 1), Eigen::Quaterniond(1, 0, 0, 0),
                    Eigen::Vector3d(1, 2, 3));
  const Ellipsoid b(Eigen::Vector3d(1, 1, 1), Eigen::Quaterniond(0.5, 0.5, 0, 0),
                    Eigen::Vector3d(3, 1, 1));
  const Contact c = contact(a, b);
  CHECK(c.scale == 0);
  CHECK(c.depth > 0);
  CHECK(c.normal.norm() == Approx(1));
}

}  // namespace ovoid

namespace ovoid {

TEST_CASE("the contact scale is the maximum of the Perram–Wertheim function, found by Newton",
          "[contact]") {
  // An independent oracle: F(λ) = λ(1 - λ) rᵀ ((1 - λ) Σ_A + λ Σ_B)⁻¹ r in world coordinates
  // (Perram & Wertheim 1985, eq. 2.8; Σ = M Mᵀ of the scaled axes) is concave on [0, 1], so a
  // ternary search brackets its maximum to rounding; s² = max F. The solver's own iteration works
  // in A's eigenframe instead and must agree — in Newton's few steps: a converged step that
  // rounds onto the bracket's end once restarted by bisection (about 50 steps).
  long iterations = 0;
  int pairs = 0;
  double worst = 0;
  for (const testkit::LabelledPair& p : test::generic_pairs().pairs) {
    const Eigen::Matrix3d sa = p.a.scaled_axes() * p.a.scaled_axes().transpose();
    const Eigen::Matrix3d sb = p.b.scaled_axes() * p.b.scaled_axes().transpose();
    const Eigen::Vector3d r = p.b.center() - p.a.center();
    auto f = [&](double l) { return l * (1 - l) * r.dot(((1 - l) * sa + l * sb).ldlt().solve(r)); };
    double lo = 0, hi = 1;
    for (int k = 0; k < 200; ++k) {
      const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      (f(m1) < f(m2) ? lo : hi) = f(m1) < f(m2) ? m1 : m2;
    }
    const double best = f(0.5 * (lo + hi));
    const Contact c = contact(p.a, p.b);
    REQUIRE(c.converged);
    if (best > 0) worst = std::max(worst, std::abs(c.scale * c.scale - best) / best);
    iterations += c.iterations;
    ++pairs;
  }
  CHECK(worst < 1e-10);
  CHECK(static_cast<double>(iterations) / pairs < 10);
}

}  // namespace ovoid
