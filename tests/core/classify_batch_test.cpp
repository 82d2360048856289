// classify_batch against the scalar classify: the same relation on every pair of every labelled
// set (and so, classify being certified, the oracle's), whatever the batch size and the position
// of a pair in it; the vector double filter's quartic is the scalar one bit for bit.
#include "core/classify_batch.h"

#include <hwy/targets.h>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "core/characteristic.h"
#include "core/classify.h"
#include "tests/core/sets.h"

namespace {

using ovoid::ClassifyResult;
using ovoid::Decider;
using ovoid::Ellipsoid;
using ovoid::testkit::PairSet;

struct Split {
  std::vector<Ellipsoid> a, b;
};
Split split(const PairSet& set) {
  Split s;
  for (const auto& p : set.pairs) {
    s.a.push_back(p.a);
    s.b.push_back(p.b);
  }
  return s;
}

/// The set with every length (centres and semi-axes) multiplied by `scale` (a power of two: the
/// relations, and the oracle's labels, are unchanged).
PairSet scaled(const PairSet& set, double scale) {
  PairSet out{set.name + " scaled", set.seed, {}};
  auto scale_one = [&](const Ellipsoid& e) {
    return Ellipsoid(e.center() * scale, e.orientation(), e.radii() * scale);
  };
  for (const auto& p : set.pairs) {
    out.pairs.push_back({scale_one(p.a), scale_one(p.b), p.truth, p.epsilon});
  }
  return out;
}

/// Checks classify_batch on the whole set against classify and the oracle; returns how many
/// pairs the vector levels decided (the deciders up to DoubleFilter).
int check_against_scalar(const PairSet& set) {
  const Split s = split(set);
  const std::vector<ClassifyResult> batch = ovoid::classify_batch(s.a, s.b);
  REQUIRE(batch.size() == set.pairs.size());
  // The same pairs in columns (EllipsoidColumns): the other entry point, other loads.
  const ovoid::EllipsoidColumns ca(s.a), cb(s.b);
  std::vector<ClassifyResult> columns(s.a.size());
  ovoid::classify_batch(ca, cb, columns.data());
  int mismatches = 0, vector_decided = 0, decider_differs = 0;
  for (size_t i = 0; i < set.pairs.size(); ++i) {
    const ClassifyResult scalar = ovoid::classify(s.a[i], s.b[i]);
    if (batch[i].relation != scalar.relation || batch[i].relation != set.pairs[i].truth ||
        columns[i].relation != scalar.relation) {
      ++mismatches;
      CAPTURE(set.name, i);
      CHECK(batch[i].relation == scalar.relation);
      CHECK(columns[i].relation == scalar.relation);
      CHECK(batch[i].relation == set.pairs[i].truth);
    }
    vector_decided +=
        static_cast<int>(batch[i].decided_by) <= static_cast<int>(Decider::DoubleFilter);
    decider_differs += batch[i].decided_by != scalar.decided_by;
  }
  std::cout << set.name << ": " << set.pairs.size() << " pairs, " << vector_decided
            << " decided in the vector levels (" << ovoid::classify_batch_target() << "), "
            << decider_differs << " by another level than the scalar classify\n";
  CHECK(mismatches == 0);
  return vector_decided;
}

}  // namespace

TEST_CASE("classify_batch answers what classify answers on every labelled set",
          "[classify][batch]") {
  SECTION("generic") {
    const PairSet& set = ovoid::test::generic_pairs();
    const int decided = check_against_scalar(set);
    // The set is representative: both relations are there, and the vector levels carry it.
    CHECK(ovoid::testkit::share(set, ovoid::Relation::Separated) > 0.3);
    CHECK(ovoid::testkit::share(set, ovoid::Relation::Overlapping) > 0.3);
    CHECK(decided > 0.99 * static_cast<double>(set.pairs.size()));
  }
  SECTION("near tangent") {
    check_against_scalar(ovoid::test::near_tangent_pairs());
  }
  SECTION("exactly touching") {
    check_against_scalar(ovoid::test::touching_pairs());
  }
  SECTION("containment") {
    check_against_scalar(ovoid::test::containment_pairs());
  }
  SECTION("extreme shapes and scales") {
    check_against_scalar(ovoid::test::extreme_pairs());
  }
  SECTION("numerical stress") {
    check_against_scalar(ovoid::test::stress_pairs());
  }
  SECTION("tiny and huge, inside and outside the pre-tests' range") {
    const PairSet& generic = ovoid::test::generic_pairs();
    PairSet part{generic.name, generic.seed,
                 std::vector<ovoid::testkit::LabelledPair>(generic.pairs.begin(),
                                                           generic.pairs.begin() + 1000)};
    const double scale = GENERATE(0x1p-300, 0x1p-100, 0x1p100, 0x1p300);
    CAPTURE(scale);
    check_against_scalar(scaled(part, scale));
  }
}

TEST_CASE("classify_batch does not depend on the batch size or a pair's place in it",
          "[classify][batch]") {
  // Mixed pairs (generic, near-tangent, touching) in every batch length from 0 to 40, starting at
  // every offset 0..7: each answer is the scalar classify's.
  const PairSet& generic = ovoid::test::generic_pairs();
  const PairSet& near = ovoid::test::near_tangent_pairs();
  const PairSet& touching = ovoid::test::touching_pairs();
  Split s;
  for (int i = 0; i < 48; ++i) {
    const PairSet& from = i % 3 == 0 ? generic : i % 3 == 1 ? near : touching;
    const auto& p = from.pairs[static_cast<size_t>(i * 7) % from.pairs.size()];
    s.a.push_back(p.a);
    s.b.push_back(p.b);
  }
  std::vector<ClassifyResult> scalar;
  for (size_t i = 0; i < s.a.size(); ++i) scalar.push_back(ovoid::classify(s.a[i], s.b[i]));
  for (size_t offset = 0; offset < 8; ++offset) {
    for (size_t n = 0; n + offset <= 48 && n <= 40; ++n) {
      std::vector<ClassifyResult> out(n + 1,
                                      ClassifyResult{ovoid::Relation::Touching, Decider::Exact});
      ovoid::classify_batch(s.a.data() + offset, s.b.data() + offset, n, out.data());
      CAPTURE(offset, n);
      for (size_t i = 0; i < n; ++i) REQUIRE(out[i].relation == scalar[offset + i].relation);
      // Nothing is written past the n answers.
      REQUIRE(out[n].relation == ovoid::Relation::Touching);
      // In columns (padded past n with copies of the last pair: never answered for).
      std::vector<ClassifyResult> in_columns(n + 1, out[n]);
      const ovoid::EllipsoidColumns ca(s.a.data() + offset, n), cb(s.b.data() + offset, n);
      REQUIRE(ca.size() == n);
      ovoid::classify_batch(ca, cb, in_columns.data());
      for (size_t i = 0; i < n; ++i) {
        REQUIRE(in_columns[i].relation == scalar[offset + i].relation);
        REQUIRE(ca.ellipsoid(i).scaled_axes() == s.a[offset + i].scaled_axes());
      }
      REQUIRE(in_columns[n].relation == ovoid::Relation::Touching);
    }
  }
}

TEST_CASE("the vector double filter's quartic is the scalar filtered quartic bit for bit",
          "[classify][batch]") {
  // Equal values and magnitudes mean the vector code evaluates the scalar expression, so the
  // scalar error coefficients d (which depend only on the expression) certify its signs.
  for (const PairSet* set : {&ovoid::test::generic_pairs(), &ovoid::test::near_tangent_pairs(),
                             &ovoid::test::extreme_pairs()}) {
    const Split s = split(*set);
    std::vector<ovoid::Quartic<ovoid::Tracked<double>>> q(s.a.size());
    ovoid::batch_quartic_values(s.a.data(), s.b.data(), s.a.size(), q.data());
    int differ = 0;
    for (size_t i = 0; i < s.a.size(); ++i) {
      const ovoid::Quartic<ovoid::Filtered<double>> f = ovoid::filtered_quartic(s.a[i], s.b[i]);
      for (int k = 0; k < 5; ++k) {
        const bool same_v =
            q[i].c[k].v == f.c[k].v || (std::isnan(q[i].c[k].v) && std::isnan(f.c[k].v));
        differ += !same_v || q[i].c[k].m != f.c[k].m;
      }
    }
    CAPTURE(set->name);
    CHECK(differ == 0);
  }
}

TEST_CASE("classify_batch rejects vectors or columns of different lengths", "[classify][batch]") {
  const std::vector<Ellipsoid> one(
      1,
      Ellipsoid(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1, 0, 0, 0), Eigen::Vector3d(1, 1, 1)));
  CHECK_THROWS_AS(ovoid::classify_batch(one, std::vector<Ellipsoid>{}), std::invalid_argument);
  std::vector<ClassifyResult> out(1);
  CHECK_THROWS_AS(
      ovoid::classify_batch(ovoid::EllipsoidColumns(one), ovoid::EllipsoidColumns(), out.data()),
      std::invalid_argument);
}

TEST_CASE("classify_batch_strided reads pairs out of an array of structs", "[classify][batch]") {
  // A row type like io/pairs_csv.h's PairRow: both ellipsoids of a pair and other data in one
  // struct; the answers are the scalar classify's.
  struct Row {
    int line;
    Ellipsoid a;
    Ellipsoid b;
  };
  const PairSet& near = ovoid::test::near_tangent_pairs();
  std::vector<Row> rows;
  for (size_t i = 0; i < near.pairs.size(); ++i) {
    rows.push_back({static_cast<int>(i), near.pairs[i].a, near.pairs[i].b});
  }
  std::vector<ClassifyResult> out(rows.size());
  ovoid::classify_batch_strided(&rows[0].a, &rows[0].b, sizeof(Row), rows.size(), out.data());
  int mismatches = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    mismatches += out[i].relation != ovoid::classify(rows[i].a, rows[i].b).relation;
  }
  CHECK(mismatches == 0);
  CHECK_THROWS_AS(ovoid::classify_batch_strided(&rows[0].a, &rows[0].b, sizeof(Row) - 4,
                                                rows.size(), out.data()),
                  std::invalid_argument);
}

TEST_CASE("every instruction set compiled in gives the scalar answers", "[classify][batch]") {
  // The dispatcher picks the best target of this CPU; each other target it can run (AVX2, SSE4,
  // the emulated 128-bit one, ...) is forced in turn, so that a machine with another CPU runs
  // tested code too.
  Split s = split(ovoid::test::generic_pairs());
  for (const PairSet* set : {&ovoid::test::near_tangent_pairs(), &ovoid::test::stress_pairs()}) {
    const Split more = split(*set);
    s.a.insert(s.a.end(), more.a.begin(), more.a.end());
    s.b.insert(s.b.end(), more.b.begin(), more.b.end());
  }
  std::vector<ovoid::Relation> scalar;
  for (size_t i = 0; i < s.a.size(); ++i)
    scalar.push_back(ovoid::classify(s.a[i], s.b[i]).relation);
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  CHECK(targets.size() >= 2);
  for (std::int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    CAPTURE(ovoid::classify_batch_target());
    CHECK(std::string(ovoid::classify_batch_target()) == hwy::TargetName(target));
    const std::vector<ClassifyResult> batch = ovoid::classify_batch(s.a, s.b);
    std::vector<ClassifyResult> columns(s.a.size());
    ovoid::classify_batch(ovoid::EllipsoidColumns(s.a), ovoid::EllipsoidColumns(s.b),
                          columns.data());
    int mismatches = 0;
    for (size_t i = 0; i < scalar.size(); ++i) {
      mismatches += batch[i].relation != scalar[i];
      mismatches += columns[i].relation != scalar[i];
    }
    std::cout << ovoid::classify_batch_target() << ": " << mismatches << " of " << scalar.size()
              << " differ from the scalar classify\n";
    CHECK(mismatches == 0);
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST_CASE("the vector centre-line test gives no wrong answer at its threshold",
          "[classify][batch]") {
  // Premise: the vector centre-line test (core/classify_batch.cpp, stage 2) decides
  // |Δc|² > |S_A^T Δc| + |S_B^T Δc| only beyond its derived error bound. Pairs are placed at the
  // threshold, Δc = t û with t = (|S_A^T û| + |S_B^T û|)(1 + k 2^-52), so that |Δc|² and the
  // support sum differ by k ulps (k = -4 ... 4), and further out (relative 2^-40, 2^-30 on either
  // side), where the test should decide. Three kinds:
  //  - axis-aligned along x (R = I, dyadic radii): the threshold is exact tangency, so the
  //    relation is known (separated above, touching at, overlapping below);
  //  - rotated, the centre line along a principal axis of both: tangency at the threshold, to
  //    rounding (the scalar classify is the oracle); with the error bounds dropped, 8 of these
  //    were answered wrongly (20 by the square-root-free variant of docs/bench.md);
  //  - random orientations (seed printed): the slabs touch but the ellipsoids need not (the
  //    scalar classify is the oracle).
  // Every instruction set must give the scalar classify's relation on every pair, also scaled by
  // 2^±115 (near the ends of the pre-tests' range, |Δc|² beyond 2^±220).
  const double scale = GENERATE(1.0, 0x1p-115, 0x1p115);
  CAPTURE(scale);
  const std::uint32_t seed = 52001;
  std::cout << "near-threshold centre-line pairs: seed " << seed << "\n";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1), radius(0.5, 2);
  auto random_quaternion = [&] {
    Eigen::Quaterniond q(unit(rng), unit(rng), unit(rng), unit(rng));
    q.normalize();
    return q;
  };
  const std::array<double, 9> ulps = {-4, -3, -2, -1, 0, 1, 2, 3, 4};
  const std::array<double, 4> far = {-0x1p-30, -0x1p-40, 0x1p-40, 0x1p-30};
  Split s;
  std::vector<int> truth;  // +1 separated, 0 touching, -1 overlapping, 2 unknown (oracle)
  std::vector<double> offset;
  auto add = [&](const Ellipsoid& a, const Ellipsoid& b, int t, double rel) {
    s.a.push_back(Ellipsoid(a.center() * scale, a.orientation(), a.radii() * scale));
    s.b.push_back(Ellipsoid(b.center() * scale, b.orientation(), b.radii() * scale));
    truth.push_back(t);
    offset.push_back(rel);
  };
  const Eigen::Quaterniond identity(1, 0, 0, 0);
  for (const double ra : {0.75, 1.0, 1.5}) {
    for (const double rb : {0.5, 1.25, 2.5}) {
      const double t0 = ra + rb;  // exact (dyadic)
      const Ellipsoid a(Eigen::Vector3d::Zero(), identity, Eigen::Vector3d(ra, 1.5 * ra, 2 * ra));
      for (const double k : ulps) {
        // t0 ± k ulps (ulp of t0, exactly representable steps).
        const double t = t0 + k * std::ldexp(1.0, std::ilogb(t0) - 52);
        const Ellipsoid b(Eigen::Vector3d(t, 0, 0), identity, Eigen::Vector3d(rb, 2 * rb, rb));
        add(a, b, k > 0 ? 1 : k == 0 ? 0 : -1, k * 0x1p-52);
      }
    }
  }
  for (int i = 0; i < 60; ++i) {
    // Rotated, with the centre line along a principal axis of both (B turned about A's first
    // axis): the threshold is tangency again, to rounding, and the oracle decides.
    const Eigen::Quaterniond qa = random_quaternion();
    const double half = 0.5 * 3.14159 * (unit(rng) + 1);
    const Eigen::Quaterniond qb = qa * Eigen::Quaterniond(std::cos(half), std::sin(half), 0, 0);
    const Eigen::Vector3d ra(radius(rng), radius(rng), radius(rng));
    const Eigen::Vector3d rb(radius(rng), radius(rng), radius(rng));
    const Ellipsoid a(Eigen::Vector3d::Zero(), qa, ra);
    const Eigen::Vector3d dir = a.rotation().col(0);
    const double t0 = ra(0) + rb(0);
    for (const double k : ulps)
      add(a, Ellipsoid(dir * (t0 * (1 + k * 0x1p-52)), qb, rb), 2, k * 0x1p-52);
    for (const double rel : far) add(a, Ellipsoid(dir * (t0 * (1 + rel)), qb, rb), 2, rel);
  }
  for (int i = 0; i < 60; ++i) {
    const Ellipsoid a(Eigen::Vector3d::Zero(), random_quaternion(),
                      Eigen::Vector3d(radius(rng), radius(rng), radius(rng)));
    const Eigen::Quaterniond qb = random_quaternion();
    const Eigen::Vector3d rb(radius(rng), radius(rng), radius(rng));
    const Eigen::Vector3d dir = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    const Ellipsoid b_shape(Eigen::Vector3d::Zero(), qb, rb);
    const double t0 = (a.scaled_axes().transpose() * dir).norm() +
                      (b_shape.scaled_axes().transpose() * dir).norm();
    for (const double k : ulps) {
      add(a, Ellipsoid(dir * (t0 * (1 + k * 0x1p-52)), qb, rb), 2, k * 0x1p-52);
    }
    for (const double rel : far) add(a, Ellipsoid(dir * (t0 * (1 + rel)), qb, rb), 2, rel);
  }
  std::vector<ClassifyResult> scalar;
  for (size_t i = 0; i < s.a.size(); ++i) scalar.push_back(ovoid::classify(s.a[i], s.b[i]));
  int known = 0;
  for (size_t i = 0; i < s.a.size(); ++i) {
    if (truth[i] == 2) continue;
    const ovoid::Relation expected = truth[i] > 0    ? ovoid::Relation::Separated
                                     : truth[i] == 0 ? ovoid::Relation::Touching
                                                     : ovoid::Relation::Overlapping;
    CAPTURE(i, offset[i]);
    CHECK(scalar[i].relation == expected);
    ++known;
  }
  CHECK(known == 81);
  const ovoid::EllipsoidColumns ca(s.a), cb(s.b);
  for (std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    CAPTURE(ovoid::classify_batch_target());
    const std::vector<ClassifyResult> batch = ovoid::classify_batch(s.a, s.b);
    std::vector<ClassifyResult> columns(s.a.size());
    ovoid::classify_batch(ca, cb, columns.data());
    int wrong = 0, line_far = 0, far_above = 0, line_near = 0;
    for (size_t i = 0; i < s.a.size(); ++i) {
      wrong += batch[i].relation != scalar[i].relation;
      wrong += columns[i].relation != scalar[i].relation;
      const bool by_line = columns[i].decided_by == Decider::CentreLineSeparation;
      if (std::fabs(offset[i]) < 0x1p-45) {
        line_near += by_line;
      } else if (offset[i] > 0) {
        ++far_above;
        line_far += by_line;
      }
    }
    std::cout << ovoid::classify_batch_target() << ": " << wrong << " wrong; centre line decided "
              << line_far << " of " << far_above << " pairs 2^-40 or 2^-30 above the threshold, "
              << line_near << " within 4 ulps\n";
    CHECK(wrong == 0);
    // The test is exercised: beyond its error bound (~1e-14 relative) it decides.
    CHECK(line_far > 0.9 * far_above);
  }
  hwy::SetSupportedTargetsForTest(0);
}
