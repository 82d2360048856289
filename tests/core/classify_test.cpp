// classify is certified: against the exact oracle it is never wrong, on every pair set, and each
// of its levels is sound on its own.
#include "core/classify.h"

#include <catch2/catch.hpp>
#include <optional>

#include "core/contact.h"
#include "core/exact.h"
#include "testkit/oracle.h"
#include "tests/core/sets.h"

namespace ovoid {
namespace {

using testkit::LabelledPair;
using testkit::PairSet;

struct Tally {
  int errors = 0;
  int deciders[kDeciderCount] = {};
};

Tally check_against_oracle(const PairSet& set) {
  Tally tally;
  for (const LabelledPair& p : set.pairs) {
    const ClassifyResult r = classify(p.a, p.b);
    ++tally.deciders[static_cast<int>(r.decided_by)];
    if (r.relation != p.truth) {
      ++tally.errors;
      UNSCOPED_INFO("wrong: truth " << to_string(p.truth) << ", classify " << to_string(r.relation)
                                    << " by " << to_string(r.decided_by) << ", epsilon "
                                    << p.epsilon);
    }
  }
  std::cout << "  " << set.name << ": decided by";
  for (int i = 0; i < kDeciderCount; ++i)
    std::cout << ' ' << to_string(static_cast<Decider>(i)) << '=' << tally.deciders[i];
  std::cout << '\n';
  return tally;
}

}  // namespace

TEST_CASE("classify agrees with the exact oracle on the thesis-style generic set", "[classify]") {
  const PairSet& set = test::generic_pairs();
  REQUIRE(set.pairs.size() == 10000);
  REQUIRE(testkit::share(set, Relation::Separated) == Approx(0.5));
  CHECK(check_against_oracle(set).errors == 0);
}

TEST_CASE("classify agrees with the exact oracle a hair either side of tangency", "[classify]") {
  const PairSet& set = test::near_tangent_pairs();
  // Both sides are represented at every ε, so the test means something.
  const double separated = testkit::share(set, Relation::Separated);
  CHECK(separated > 0.3);
  CHECK(separated < 0.7);
  CHECK(check_against_oracle(set).errors == 0);
}

TEST_CASE("classify says touching exactly for exactly touching pairs", "[classify]") {
  const PairSet& set = test::touching_pairs();
  REQUIRE_FALSE(set.pairs.empty());  // else the loop below asserts nothing
  for (const LabelledPair& p : set.pairs) REQUIRE(p.truth == Relation::Touching);
  CHECK(check_against_oracle(set).errors == 0);
}

TEST_CASE("containment and internal tangency are overlap", "[classify]") {
  const PairSet& set = test::containment_pairs();
  REQUIRE_FALSE(set.pairs.empty());
  for (const LabelledPair& p : set.pairs) REQUIRE(p.truth == Relation::Overlapping);
  CHECK(check_against_oracle(set).errors == 0);
}

TEST_CASE("classify agrees with the exact oracle on needles, pancakes, far and tiny pairs",
          "[classify]") {
  const PairSet& set = test::extreme_pairs();
  const double separated = testkit::share(set, Relation::Separated);
  CHECK(separated > 0.2);
  CHECK(separated < 0.8);
  CHECK(check_against_oracle(set).errors == 0);
}

TEST_CASE("every level of classify is sound on its own", "[classify]") {
  const PairSet* sets[] = {&test::generic_pairs(), &test::near_tangent_pairs(),
                           &test::touching_pairs(), &test::containment_pairs(),
                           &test::extreme_pairs()};
  for (const PairSet* set : sets) {
    CAPTURE(set->name);
    int prefilter = 0, filtered = 0, wider = 0, wrong = 0;
    const size_t stride = set->name == "generic" ? 7 : 1;  // the exact level is slow: sample
    for (size_t i = 0; i < set->pairs.size(); ++i) {
      const LabelledPair& p = set->pairs[i];
      if (std::optional<Relation> r = prefilter_level(p.a, p.b)) {
        ++prefilter;
        wrong += *r != p.truth;
      }
      if (std::optional<Relation> r = double_filter_level(p.a, p.b)) {
        ++filtered;
        wrong += *r != p.truth;
      }
      if (std::optional<Relation> r = double_double_level(p.a, p.b)) {
        ++wider;
        wrong += *r != p.truth;
      }
      if (i % stride == 0) wrong += exact_level(p.a, p.b) != p.truth;
    }
    std::cout << "  " << set->name << ": prefilter decides " << prefilter << ", double filter "
              << filtered << ", double-double " << wider << " of " << set->pairs.size() << '\n';
    CHECK(wrong == 0);
  }
}

TEST_CASE("the exact level decides every near-tangent pair alone", "[classify]") {
  for (const LabelledPair& p : test::near_tangent_pairs().pairs)
    REQUIRE(exact_relation(p.a, p.b) == p.truth);
}

TEST_CASE("the thesis variants are right on the generic set", "[classify]") {
  const Method method =
      GENERATE(Method::CofactorSturm, Method::CofactorDescartes, Method::RearrangedSturm,
               Method::RearrangedDescartes, Method::ContactFunction);
  CAPTURE(to_string(method));
  int wrong = 0;
  for (const LabelledPair& p : test::generic_pairs().pairs)
    wrong += classify_with(method, p.a, p.b) != p.truth;
  CHECK(wrong == 0);
}

TEST_CASE("classify is symmetric", "[classify]") {
  const PairSet* sets[] = {&test::near_tangent_pairs(), &test::touching_pairs(),
                           &test::containment_pairs(), &test::extreme_pairs()};
  for (const PairSet* set : sets) {
    for (const LabelledPair& p : set->pairs)
      REQUIRE(classify(p.a, p.b).relation == classify(p.b, p.a).relation);
  }
}

// Premise: scaling every coordinate and semi-axis by a power of two, or a quaternion by a power of
// two, maps the exact ellipsoids onto exactly scaled (or identical) ones, so the exact relation is
// unchanged — even at exact tangency. A general rigid motion rounds, so it is checked only on
// pairs whose contact scale s is at least 1e-6 from 1.
TEST_CASE("classify is invariant under a common scaling and a common rigid motion", "[classify]") {
  SECTION("common power-of-two scaling, on every set, tangency included") {
    const int exponent = GENERATE(-40, -3, 5, 60);
    CAPTURE(exponent);
    const double k = std::ldexp(1.0, exponent);
    const PairSet* sets[] = {&test::near_tangent_pairs(), &test::touching_pairs(),
                             &test::containment_pairs()};
    for (const PairSet* set : sets) {
      for (const LabelledPair& p : set->pairs) {
        const Ellipsoid a(p.a.center() * k, Eigen::Quaterniond(p.a.orientation().coeffs() * 4.0),
                          p.a.radii() * k);
        const Ellipsoid b(p.b.center() * k, p.b.orientation(), p.b.radii() * k);
        REQUIRE(classify(a, b).relation == p.truth);
      }
    }
  }
  SECTION("common power-of-two scaling over the whole exponent range") {
    // Down to where coordinates become subnormal and up to where they overflow: the pre-tests'
    // relative bounds fail there (a sweep found touching pairs called separated at 2^-270), so
    // classify must rescale or go exact. Scalings that would lose a bit are skipped.
    const int exponent =
        GENERATE(-1060, -1000, -700, -400, -300, -270, -200, -129, 129, 200, 400, 700, 1000, 1020);
    CAPTURE(exponent);
    auto scaled = [&](const Ellipsoid& e) -> std::optional<Ellipsoid> {
      const Eigen::Vector3d c = e.center() * std::ldexp(1.0, exponent);
      const Eigen::Vector3d r = e.radii() * std::ldexp(1.0, exponent);
      for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(c(i)) || !std::isfinite(r(i)) ||
            std::ldexp(c(i), -exponent) != e.center()(i) ||
            std::ldexp(r(i), -exponent) != e.radii()(i))
          return std::nullopt;
      }
      return Ellipsoid(c, e.orientation(), r);
    };
    int checked = 0;
    const PairSet* sets[] = {&test::near_tangent_pairs(), &test::touching_pairs(),
                             &test::containment_pairs()};
    for (const PairSet* set : sets) {
      for (size_t i = 0; i < set->pairs.size(); i += 7) {
        const LabelledPair& p = set->pairs[i];
        const std::optional<Ellipsoid> a = scaled(p.a), b = scaled(p.b);
        if (!a || !b) continue;
        CAPTURE(set->name, i);
        REQUIRE(classify(*a, *b).relation == p.truth);
        ++checked;
      }
    }
    CHECK(checked > 20);
  }
  SECTION("common rigid motion, on pairs with margin") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(0, 6.283185307179586), shift(-50, 50);
    int checked = 0;
    for (const LabelledPair& p : test::generic_pairs().pairs) {
      if (std::fabs(contact(p.a, p.b).scale - 1) < 1e-6) continue;
      const Eigen::Quaterniond q = testkit::euler_quaternion(angle(rng), angle(rng), angle(rng));
      const Eigen::Vector3d t(shift(rng), shift(rng), shift(rng));
      const Ellipsoid a(q * p.a.center() + t, q * p.a.orientation(), p.a.radii());
      const Ellipsoid b(q * p.b.center() + t, q * p.b.orientation(), p.b.radii());
      REQUIRE(classify(a, b).relation == p.truth);
      ++checked;
    }
    CHECK(checked > 9900);
  }
}

TEST_CASE("classify agrees with the contact function wherever the margin is wide", "[classify]") {
  const PairSet* sets[] = {&test::generic_pairs(), &test::near_tangent_pairs()};
  int compared = 0;
  for (const PairSet* set : sets) {
    for (const LabelledPair& p : set->pairs) {
      const double s = contact(p.a, p.b).scale;
      if (std::fabs(s - 1) < 1e-9) continue;
      REQUIRE(classify(p.a, p.b).relation == (s > 1 ? Relation::Separated : Relation::Overlapping));
      ++compared;
    }
  }
  CHECK(compared > 10000);
}

TEST_CASE("method names round-trip", "[classify]") {
  for (int i = 0; i < kMethodCount; ++i) {
    const Method m = static_cast<Method>(i);
    REQUIRE(parse_method(to_string(m)) == m);
  }
  CHECK_FALSE(parse_method("fastest").has_value());
}

}  // namespace ovoid
