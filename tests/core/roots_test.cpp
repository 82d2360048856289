// Root tests on quartics whose roots are known: the thesis's Sturm and Descartes variants, the
// certified Sturm signs, and the exact count.
#include "core/roots.h"

#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "core/bounded.h"
#include "core/exact.h"

namespace ovoid {
namespace {

// Monic quartic with real roots `real` and complex pairs alpha ± i beta.
Quartic<double> from_roots(std::vector<double> real,
                           std::vector<std::pair<double, double>> complex = {}) {
  std::vector<double> p{1};
  auto times = [&](const std::vector<double>& q) {
    std::vector<double> r(p.size() + q.size() - 1, 0.0);
    for (size_t i = 0; i < p.size(); ++i)
      for (size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
    p = r;
  };
  for (double r : real) times({-r, 1});
  for (auto [a, b] : complex) times({a * a + b * b, -2 * a, 1});
  REQUIRE(p.size() == 5);
  return Quartic<double>{{p[0], p[1], p[2], p[3], p[4]}};
}

Quartic<Bounded<double>> exact_inputs(const Quartic<double>& f) {
  Quartic<Bounded<double>> g;
  for (int k = 0; k < 5; ++k) g.c[k] = Bounded<double>::exact(f.c[k]);
  return g;
}

std::optional<Relation> certified(const Quartic<double>& f) {
  return sturm_decide(exact_inputs(f)).relation;
}

int exact_count(const Quartic<double>& f) {
  std::vector<Dyadic> p;
  for (double c : f.c) p.emplace_back(c);
  return exact_positive_root_count(p);
}

}  // namespace

TEST_CASE("Sturm, Descartes and the certified and exact counts on quartics with known roots",
          "[roots]") {
  struct Case {
    const char* name;
    Quartic<double> f;
    Relation relation;
  };
  const Case cases[] = {
      {"two negative, two positive", from_roots({-1, -2, 0.5, 3}), Relation::Separated},
      {"four negative", from_roots({-1, -2, -3, -4}), Relation::Overlapping},
      {"two negative, complex pair with positive real part", from_roots({-1, -2}, {{0.5, 1}}),
       Relation::Overlapping},
      {"two negative, complex pair with negative real part", from_roots({-1, -3}, {{-2, 0.5}}),
       Relation::Overlapping},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    CHECK(sturm_relation(c.f) == c.relation);
    CHECK(descartes_relation(c.f) == c.relation);
    CHECK(certified(c.f) == c.relation);
    CHECK(exact_count(c.f) == (c.relation == Relation::Separated ? 2 : 0));
  }
}

// Premise (STUDY.md §2): every pair of spheres gives f an exact negative double root, where the
// discriminant vanishes. The certified Sturm test must still decide (the last Sturm element then
// has the same sign at 0 and at infinity as its predecessor allows), and the exact count too.
TEST_CASE("an exact negative double root defeats the discriminant but not the certified Sturm test",
          "[roots]") {
  const Quartic<double> separated = from_roots({-1, -1, 1, 2});
  const Quartic<double> overlapping = from_roots({-1, -1}, {{0.5, 1}});
  CHECK(quartic_discriminant(separated) == 0);
  CHECK(quartic_discriminant(overlapping) == 0);
  CHECK(certified(separated) == Relation::Separated);
  CHECK(certified(overlapping) == Relation::Overlapping);
  CHECK(exact_count(separated) == 2);
  CHECK(exact_count(overlapping) == 0);
}

TEST_CASE("a positive double root is touching, and only the exact count can say so", "[roots]") {
  const Quartic<double> touching = from_roots({-1, -2, 2, 2});
  CHECK(exact_count(touching) == 1);
  CHECK_FALSE(certified(touching).has_value());
}

TEST_CASE("the quartic discriminant is the product of squared root differences", "[roots]") {
  CHECK(quartic_discriminant(from_roots({1, 2, 3, 4})) == Approx(144));
  CHECK(quartic_discriminant(from_roots({-1, -2}, {{0.5, 1}})) < 0);
}

TEST_CASE("the thesis Sturm count matches the number of positive roots on random quartics",
          "[roots]") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> root(0.2, 5);
  int positive_total = 0;
  for (int k = 0; k < 2000; ++k) {
    const int positives = k % 3 == 0 ? 0 : 2;
    std::vector<double> roots{-root(rng), -root(rng) - 6};
    if (positives) {
      const double r = root(rng);
      roots.push_back(r);
      roots.push_back(r + 0.5 + root(rng));
    } else {
      roots.push_back(-root(rng) - 12);
      roots.push_back(-root(rng) - 18);
    }
    const Quartic<double> f = from_roots(roots);
    REQUIRE(sturm_positive_roots(f) == positives);
    REQUIRE(certified(f).value_or(Relation::Touching) ==
            (positives ? Relation::Separated : Relation::Overlapping));
    positive_total += positives;
  }
  CHECK(positive_total > 2000);
}

TEST_CASE("the thesis Sturm special case p = 0 is handled", "[roots]") {
  // x^4 + 4x^3 + 6x^2 + dx + e has p = 3b²/16 - c/2 = 0.
  const Quartic<double> all_negative = from_roots({-1, -1, -1, -1});  // (x+1)^4: p = 0, q = 0
  CHECK(sturm_positive_roots(all_negative) == 0);
  const Quartic<double> f{{-1, 0, 6, 4, 1}};  // p = 0, q != 0
  CHECK(exact_count(f) == sturm_positive_roots(f));
}

}  // namespace ovoid
