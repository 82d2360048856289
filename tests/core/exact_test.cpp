// Dyadic arithmetic is exact, and the exact Sturm count handles repeated roots and vanishing
// leading coefficients.
#include "core/exact.h"

#include <catch2/catch.hpp>
#include <random>

#include "core/classify.h"
#include "tests/core/sets.h"

namespace ovoid {
namespace {

mpq_class to_rational(const Dyadic& x) {
  mpq_class r(x.mantissa());
  if (x.exponent() >= 0) {
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(x.exponent()));
  } else {
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-x.exponent()));
  }
  return r;
}

std::vector<Dyadic> poly(std::initializer_list<int> coefficients) {
  std::vector<Dyadic> p;
  for (int c : coefficients) p.emplace_back(c);
  return p;
}

}  // namespace

TEST_CASE("Dyadic arithmetic equals rational arithmetic", "[exact]") {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> m(-1, 1);
  std::uniform_int_distribution<int> e(-1000, 1000);
  for (int k = 0; k < 5000; ++k) {
    const double x = std::ldexp(m(rng), e(rng)), y = std::ldexp(m(rng), e(rng) / 8);
    const Dyadic dx(x), dy(y);
    const mpq_class qx(x), qy(y);
    REQUIRE(to_rational(dx) == qx);
    REQUIRE(to_rational(dx + dy) == qx + qy);
    REQUIRE(to_rational(dx - dy) == qx - qy);
    REQUIRE(to_rational(dx * dy) == qx * qy);
    REQUIRE(to_rational(-dx) == -qx);
    REQUIRE((dx - dx).is_zero());
    REQUIRE((dx - dy).sign() == sgn(qx - qy));
  }
  CHECK(Dyadic(std::numeric_limits<double>::denorm_min()).to_double() ==
        std::numeric_limits<double>::denorm_min());
}

TEST_CASE("the exact Sturm count counts distinct positive roots, repeated roots included",
          "[exact]") {
  CHECK(exact_positive_root_count(poly({1, 4, 6, 4, 1})) == 0);      // (x+1)^4
  CHECK(exact_positive_root_count(poly({1, -4, 6, -4, 1})) == 1);    // (x-1)^4
  CHECK(exact_positive_root_count(poly({4, -12, 13, -6, 1})) == 2);  // (x-1)^2 (x-2)^2
  CHECK(exact_positive_root_count(poly({-2, -5, -3, 1, 1})) == 1);   // (x+1)^3 (x-2)
  CHECK(exact_positive_root_count(poly({2, 1, -3, -1, 1})) == 2);    // (x+1)^2 (x-1)(x-2)
  CHECK(exact_positive_root_count(poly({1, 0, 1, 0, 1})) == 0);      // (x²+x+1)(x²-x+1)
  CHECK(exact_positive_root_count(poly({6, 2, -3, 2, 1})) == 0);     // (x²-2x+2)(x+1)(x+3)
  CHECK(exact_positive_root_count(poly({-1, 0, 1})) == 1);           // x² - 1
}

TEST_CASE("exact sphere comparison and the exact quartic agree on sphere pairs", "[exact]") {
  int spheres = 0;
  for (const testkit::LabelledPair& p : test::touching_pairs().pairs) {
    if (!(p.a.is_sphere() && p.b.is_sphere())) continue;
    REQUIRE(exact_sphere_relation(p.a, p.b) == Relation::Touching);
    REQUIRE(exact_relation(p.a, p.b) == Relation::Touching);
    ++spheres;
  }
  CHECK(spheres > 100);
}

}  // namespace ovoid
