// classify_batch against the scalar classify: the same relation on every pair of every labelled
// set (and so, classify being certified, the oracle's), whatever the batch size and the position
// of a pair in it; the vector double filter's quartic is the scalar one bit for bit.
#include "core/classify_batch.h"

#include <hwy/targets.h>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <iostream>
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
