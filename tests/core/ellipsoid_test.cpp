// Ellipsoid: validation, and the error bounds of its stored rounded data, checked against exact
// rational values (the certified classifier relies on these bounds).
#include "core/ellipsoid.h"

#include <gmpxx.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.h"

namespace ovoid {
namespace {

const Eigen::Quaterniond kIdentity(1, 0, 0, 0);

// The exact R(q)/|q|² entry (i, j) as a rational.
mpq_class exact_rotation(const Eigen::Quaterniond& q, int i, int j) {
  const mpq_class w(q.w()), x(q.x()), y(q.y()), z(q.z());
  const mpq_class n = w * w + x * x + y * y + z * z;
  const mpq_class p[3][3] = {
      {w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
      {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
      {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
  return p[i][j] / n;
}

Eigen::Quaterniond random_quaternion(std::mt19937& rng) {
  std::uniform_real_distribution<double> c(-1, 1);
  std::uniform_int_distribution<int> e(-300, 300);
  const double scale = std::ldexp(1.0, e(rng));
  return Eigen::Quaterniond(c(rng) * scale, c(rng) * scale, c(rng) * scale, c(rng) * scale);
}

}  // namespace

TEST_CASE("ellipsoid rejects invalid input, naming what is wrong", "[ellipsoid]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(Ellipsoid(Eigen::Vector3d(nan, 0, 0), kIdentity, Eigen::Vector3d(1, 1, 1)),
                    Contains("centre"));
  CHECK_THROWS_WITH(Ellipsoid(Eigen::Vector3d(0, inf, 0), kIdentity, Eigen::Vector3d(1, 1, 1)),
                    Contains("centre"));
  CHECK_THROWS_WITH(Ellipsoid(Eigen::Vector3d::Zero(), kIdentity, Eigen::Vector3d(1, 0, 1)),
                    Contains("semi-axes"));
  CHECK_THROWS_WITH(Ellipsoid(Eigen::Vector3d::Zero(), kIdentity, Eigen::Vector3d(1, -2, 1)),
                    Contains("semi-axes"));
  CHECK_THROWS_WITH(Ellipsoid(Eigen::Vector3d::Zero(), kIdentity, Eigen::Vector3d(1, nan, 1)),
                    Contains("semi-axes"));
  CHECK_THROWS_WITH(Ellipsoid(Eigen::Vector3d::Zero(), kIdentity, Eigen::Vector3d(inf, 1, 1)),
                    Contains("semi-axes"));
  CHECK_THROWS_WITH(
      Ellipsoid(Eigen::Vector3d::Zero(), Eigen::Quaterniond(0, 0, 0, 0), Eigen::Vector3d(1, 1, 1)),
      Contains("quaternion"));
  CHECK_THROWS_WITH(Ellipsoid(Eigen::Vector3d::Zero(), Eigen::Quaterniond(nan, 0, 0, 0),
                              Eigen::Vector3d(1, 1, 1)),
                    Contains("quaternion"));
  CHECK_THROWS_AS(Ellipsoid(Eigen::Vector3d::Zero(), kIdentity, Eigen::Vector3d(0, 0, 0)),
                  InputError);
}

TEST_CASE("rotation entries lie within the stated bound of the exact R(q)/|q|^2", "[ellipsoid]") {
  std::mt19937 rng(11);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Quaterniond q = random_quaternion(rng);
    const Ellipsoid e(Eigen::Vector3d::Zero(), q, Eigen::Vector3d(1, 2, 3));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const mpq_class error = abs(mpq_class(e.rotation()(i, j)) - exact_rotation(q, i, j));
        REQUIRE(error.get_d() <= kRotationEntryError);
      }
    }
  }
}

TEST_CASE("scaled axes and inverse scaled axes lie within their stated bounds", "[ellipsoid]") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> r(0.01, 100);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Quaterniond q = random_quaternion(rng);
    const Eigen::Vector3d radii(r(rng), r(rng), r(rng));
    const Ellipsoid e(Eigen::Vector3d::Zero(), q, radii);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const mpq_class exact_s = exact_rotation(q, i, j) * mpq_class(radii(j));
        REQUIRE(mpq_class(abs(mpq_class(e.scaled_axes()(i, j)) - exact_s)).get_d() <=
                kScaledAxisError * radii(j));
        const mpq_class exact_w = exact_rotation(q, j, i) / mpq_class(radii(i));
        REQUIRE(mpq_class(abs(mpq_class(e.inverse_scaled_axes()(i, j)) - exact_w)).get_d() <=
                kInverseScaledAxisError * e.inverse_radii()(i));
      }
    }
  }
}

TEST_CASE("the bounding box contains the exact ellipsoid and is tight", "[ellipsoid]") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> r(0.1, 10);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Quaterniond q = random_quaternion(rng);
    const Eigen::Vector3d radii(r(rng), r(rng), r(rng));
    const Ellipsoid e(Eigen::Vector3d(r(rng), -r(rng), r(rng)), q, radii);
    for (int i = 0; i < 3; ++i) {
      // Exact squared half extent: sum_j R_ij² r_j².
      mpq_class extent2 = 0;
      for (int j = 0; j < 3; ++j) {
        const mpq_class s = exact_rotation(q, i, j) * mpq_class(radii(j));
        extent2 += s * s;
      }
      const mpq_class stored(e.box_half_extents()(i));
      REQUIRE(stored * stored >= extent2);
      REQUIRE(e.box_half_extents()(i) <= std::sqrt(extent2.get_d()) * (1 + 1e-12));
      const Aabb box = e.aabb();
      REQUIRE(box.min(i) < e.center()(i) - std::sqrt(extent2.get_d()) * (1 - 1e-12));
      REQUIRE(box.max(i) > e.center()(i) + std::sqrt(extent2.get_d()) * (1 - 1e-12));
      // Exactly: the rounded box holds centre ∓ the stored half extent.
      REQUIRE(mpq_class(box.min(i)) <= mpq_class(e.center()(i)) - stored);
      REQUIRE(mpq_class(box.max(i)) >= mpq_class(e.center()(i)) + stored);
    }
  }
}

TEST_CASE(
    "the bounding box is rounded outwards at zero and subnormal and power-of-two and extreme ends",
    "[ellipsoid]") {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double centres[] = {0.0,  tiny,   -tiny,   1.0,   -1.0,   0x1p-1022, 3 * tiny,
                            0.75, 0x1p20, -0x1p20, 1e300, -1e300, 0.1,       -0.3};
  const double radii[] = {1.0, 0.25, 0x1p-500, 1e-150, 0.1, 1e100};
  for (const double c : centres) {
    for (const double r : radii) {
      CAPTURE(c, r);
      const Ellipsoid e(Eigen::Vector3d(c, -c, c), Eigen::Quaterniond::Identity(),
                        Eigen::Vector3d(r, r, r));
      const Aabb box = e.aabb();
      for (int i = 0; i < 3; ++i) {
        const mpq_class centre(e.center()(i)), half(e.box_half_extents()(i));
        REQUIRE(mpq_class(box.min(i)) <= centre - half);
        REQUIRE(mpq_class(box.max(i)) >= centre + half);
        // At least one float beyond the rounded end, and not far beyond it.
        const double lo = e.center()(i) - e.box_half_extents()(i);
        const double hi = e.center()(i) + e.box_half_extents()(i);
        REQUIRE(box.min(i) <= std::nextafter(lo, -HUGE_VAL));
        REQUIRE(box.max(i) >= std::nextafter(hi, HUGE_VAL));
        REQUIRE(box.min(i) >= lo - 4 * (std::abs(lo) * 0x1p-52 + tiny));
        REQUIRE(box.max(i) <= hi + 4 * (std::abs(hi) * 0x1p-52 + tiny));
      }
    }
  }
}

TEST_CASE("the quadric is negative inside, zero on the surface, positive outside", "[ellipsoid]") {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> r(0.5, 3), c(-5, 5), angle(-1, 1);
  for (int k = 0; k < 200; ++k) {
    const Ellipsoid e(Eigen::Vector3d(c(rng), c(rng), c(rng)),
                      Eigen::Quaterniond(angle(rng), angle(rng), angle(rng), angle(rng)),
                      Eigen::Vector3d(r(rng), r(rng), r(rng)));
    const Eigen::Matrix4d a = e.quadric();
    const Eigen::Vector3d dir = Eigen::Vector3d(angle(rng), angle(rng), angle(rng)).normalized();
    // The surface point along dir: centre + dir / sqrt(level(centre + dir) ).
    const Eigen::Vector3d surface = e.center() + dir / std::sqrt(e.level(e.center() + dir));
    auto form = [&](const Eigen::Vector3d& x) { return x.homogeneous().dot(a * x.homogeneous()); };
    CHECK(form(e.center()) == Approx(-1.0));
    CHECK(std::fabs(form(surface)) < 1e-12);
    CHECK(form(e.center() + 1.01 * (surface - e.center())) > 0);
    CHECK(form(e.center() + 0.99 * (surface - e.center())) < 0);
    // The support function reaches the surface point's projection and no further.
    CHECK(e.support(dir) >= dir.dot(surface) - 1e-12);
  }
}

TEST_CASE("enclosing and core spheres bracket the ellipsoid", "[ellipsoid]") {
  const Ellipsoid e(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(0.3, 0.1, -0.7, 0.2),
                    Eigen::Vector3d(0.5, 2, 1.25));
  CHECK(e.enclosing_sphere().radius == 2);
  CHECK(e.core_sphere().radius == 0.5);
  CHECK(e.enclosing_sphere().center == e.center());
  CHECK(e.volume() == Approx(4.0 / 3.0 * 3.14159265358979323846 * 1.25));
  CHECK_FALSE(e.is_sphere());
  CHECK(Ellipsoid(Eigen::Vector3d::Zero(), kIdentity, Eigen::Vector3d(2, 2, 2)).is_sphere());
}

}  // namespace ovoid
