// ovoid_core_bench — ns per pair of ovoid's core tests and of the peer, FCL, in one run on the same
// pairs (Google Benchmark). The pair sets come from testkit/pairsets.h, labelled by the exact
// oracle, and are built before anything is timed; ellipsoid and FCL object construction are timed
// by benchmarks of their own. Each benchmark iteration tests one pair, cycling through its set, so
// the reported time is ns per pair; run with --benchmark_repetitions (default below) for medians.
// Counters: pairs (set size), false_collide / false_separate (against the oracle, from an untimed
// pass), and for classify the share of pairs each level decided (share_<level>).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>

#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "bench/machine.h"
#include "bench/peers.h"
#include "core/classify.h"
#include "core/classify_batch.h"
#include "core/contact.h"
#include "core/prefilter.h"
#include "testkit/pairsets.h"

namespace {

using ovoid::Ellipsoid;
using ovoid::Relation;
using ovoid::testkit::PairSet;

// Fixed seeds (printed in the benchmark context).
constexpr std::uint32_t kGenericSeed = 51001;
constexpr std::uint32_t kNearTangentSeed = 51002;
constexpr std::uint32_t kTouchingSeed = 51003;
constexpr std::uint32_t kStressSeed = 51004;
constexpr int kGenericPerClass = 5000;      // thesis §5.1.1: 5,000 colliding + 5,000 separated
constexpr int kNearTangentPerEpsilon = 50;  // x 2 sides x 14 values of ε
constexpr int kTouchingPairs = 1000;
constexpr int kStressPairsPerKind = 100;  // x 6 kinds (testkit::stress_kind)
constexpr int kRepetitions = 9;

const PairSet& generic_pairs() {
  static const PairSet set =
      ovoid::testkit::generic_set(kGenericSeed, kGenericPerClass, kGenericPerClass);
  return set;
}
const PairSet& near_tangent_pairs() {
  static const PairSet set =
      ovoid::testkit::near_tangent_set(kNearTangentSeed, kNearTangentPerEpsilon);
  return set;
}
const PairSet& touching_pairs() {
  static const PairSet set = ovoid::testkit::touching_set(kTouchingSeed, kTouchingPairs);
  return set;
}

// The numerical stress set (issue 7) split by kind: "stress-" + testkit::stress_kind(k).
const PairSet& stress_pairs(const std::string& name) {
  static const std::vector<PairSet> kinds = [] {
    const PairSet all = ovoid::testkit::stress_set(kStressSeed, 6 * kStressPairsPerKind);
    std::vector<PairSet> by_kind(6);
    for (int k = 0; k < 6; ++k) {
      by_kind[k].name = std::string("stress-") + ovoid::testkit::stress_kind(k);
      by_kind[k].seed = all.seed;
    }
    for (size_t i = 0; i < all.pairs.size(); ++i) by_kind[i % 6].pairs.push_back(all.pairs[i]);
    return by_kind;
  }();
  for (const PairSet& set : kinds) {
    if (set.name == name) return set;
  }
  return kinds.front();
}

const PairSet& pairs_named(const std::string& name) {
  if (name == "generic") return generic_pairs();
  if (name == "near-tangent") return near_tangent_pairs();
  if (name.rfind("stress-", 0) == 0) return stress_pairs(name);
  return touching_pairs();
}

// The FCL objects of a set, built once (their construction is timed by BM_construct_fcl).
struct FclSet {
  std::vector<ovoid::bench::FclEllipsoid> a, b;
};
const FclSet& fcl_objects(const std::string& name) {
  static std::vector<std::pair<std::string, FclSet>> cache;
  for (const auto& entry : cache) {
    if (entry.first == name) return entry.second;
  }
  FclSet objects;
  for (const auto& p : pairs_named(name).pairs) {
    objects.a.emplace_back(p.a);
    objects.b.emplace_back(p.b);
  }
  cache.emplace_back(name, std::move(objects));
  return cache.back().second;
}

// An untimed pass: error counts of a collide/separate answer against the oracle.
template <class Answer>
void count_errors(benchmark::State& state, const PairSet& set, Answer collide_of) {
  int false_collide = 0, false_separate = 0;
  for (size_t i = 0; i < set.pairs.size(); ++i) {
    const bool truth = ovoid::collides(set.pairs[i].truth);
    const bool answer = collide_of(i);
    false_collide += answer && !truth;
    false_separate += !answer && truth;
  }
  state.counters["pairs"] = static_cast<double>(set.pairs.size());
  state.counters["false_collide"] = false_collide;
  state.counters["false_separate"] = false_separate;
}

// Times `test(i)` for pair i, one pair per iteration, cycling through n pairs.
template <class Test>
void time_pairs(benchmark::State& state, size_t n, Test test) {
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(test(i));
    if (++i == n) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_thesis_variant(benchmark::State& state, ovoid::Method method, const std::string& set_name) {
  const PairSet& set = pairs_named(set_name);
  const auto& p = set.pairs;
  count_errors(state, set, [&](size_t i) {
    return ovoid::collides(ovoid::classify_with(method, p[i].a, p[i].b));
  });
  time_pairs(state, p.size(),
             [&](size_t i) { return ovoid::classify_with(method, p[i].a, p[i].b); });
}

void BM_classify(benchmark::State& state, const std::string& set_name) {
  const PairSet& set = pairs_named(set_name);
  const auto& p = set.pairs;
  int decided[ovoid::kDeciderCount] = {};
  count_errors(state, set, [&](size_t i) {
    const ovoid::ClassifyResult r = ovoid::classify(p[i].a, p[i].b);
    ++decided[static_cast<int>(r.decided_by)];
    return ovoid::collides(r.relation);
  });
  for (int k = 0; k < ovoid::kDeciderCount; ++k) {
    state.counters[std::string("share_") + ovoid::to_string(static_cast<ovoid::Decider>(k))] =
        static_cast<double>(decided[k]) / p.size();
  }
  time_pairs(state, p.size(), [&](size_t i) { return ovoid::classify(p[i].a, p[i].b).relation; });
}

// classify_batch (SIMD levels, run-time dispatch) on the whole set per iteration; the counter
// ns_per_pair is the CPU time of an iteration divided by the set's size.
void BM_classify_batch(benchmark::State& state, const std::string& set_name) {
  const PairSet& set = pairs_named(set_name);
  std::vector<Ellipsoid> a, b;
  for (const auto& p : set.pairs) {
    a.push_back(p.a);
    b.push_back(p.b);
  }
  std::vector<ovoid::ClassifyResult> out(a.size());
  ovoid::classify_batch(a.data(), b.data(), a.size(), out.data());
  count_errors(state, set, [&](size_t i) { return ovoid::collides(out[i].relation); });
  for (auto _ : state) {
    ovoid::classify_batch(a.data(), b.data(), a.size(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(a.size()));
  state.counters["ns_per_pair"] = benchmark::Counter(
      static_cast<double>(a.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(ovoid::classify_batch_target());
}

// classify_batch on pairs in columns (EllipsoidColumns, built once before timing: their build is
// BM_columns_build), the whole set per iteration; ns_per_pair as above.
void BM_classify_columns(benchmark::State& state, const std::string& set_name) {
  const PairSet& set = pairs_named(set_name);
  std::vector<Ellipsoid> a, b;
  for (const auto& p : set.pairs) {
    a.push_back(p.a);
    b.push_back(p.b);
  }
  const ovoid::EllipsoidColumns ca(a), cb(b);
  std::vector<ovoid::ClassifyResult> out(a.size());
  ovoid::classify_batch(ca, cb, out.data());
  count_errors(state, set, [&](size_t i) { return ovoid::collides(out[i].relation); });
  for (auto _ : state) {
    ovoid::classify_batch(ca, cb, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(a.size()));
  state.counters["ns_per_pair"] = benchmark::Counter(
      static_cast<double>(a.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(ovoid::classify_batch_target());
}

// Building the columns of both ellipsoids of every pair of the generic set; ns_per_pair.
void BM_columns_build(benchmark::State& state) {
  std::vector<Ellipsoid> a, b;
  for (const auto& p : generic_pairs().pairs) {
    a.push_back(p.a);
    b.push_back(p.b);
  }
  for (auto _ : state) {
    const ovoid::EllipsoidColumns ca(a), cb(b);
    benchmark::DoNotOptimize(ca.column(0));
    benchmark::DoNotOptimize(cb.column(0));
  }
  state.counters["ns_per_pair"] = benchmark::Counter(
      static_cast<double>(a.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_exact_level(benchmark::State& state, const std::string& set_name) {
  const auto& p = pairs_named(set_name).pairs;
  count_errors(state, pairs_named(set_name),
               [&](size_t i) { return ovoid::collides(ovoid::exact_level(p[i].a, p[i].b)); });
  time_pairs(state, p.size(), [&](size_t i) { return ovoid::exact_level(p[i].a, p[i].b); });
}

void BM_contact(benchmark::State& state, const std::string& set_name) {
  const auto& p = pairs_named(set_name).pairs;
  count_errors(state, pairs_named(set_name),
               [&](size_t i) { return ovoid::contact(p[i].a, p[i].b).scale <= 1; });
  time_pairs(state, p.size(), [&](size_t i) { return ovoid::contact(p[i].a, p[i].b).scale; });
}

void BM_enclosing_spheres_separated(benchmark::State& state) {
  const auto& p = generic_pairs().pairs;
  time_pairs(state, p.size(),
             [&](size_t i) { return ovoid::enclosing_spheres_separated(p[i].a, p[i].b); });
  state.counters["pairs"] = static_cast<double>(p.size());
}

void BM_core_spheres_overlap(benchmark::State& state) {
  const auto& p = generic_pairs().pairs;
  time_pairs(state, p.size(),
             [&](size_t i) { return ovoid::core_spheres_overlap(p[i].a, p[i].b); });
  state.counters["pairs"] = static_cast<double>(p.size());
}

void BM_boxes_separated(benchmark::State& state) {
  const auto& p = generic_pairs().pairs;
  time_pairs(state, p.size(), [&](size_t i) { return ovoid::boxes_separated(p[i].a, p[i].b); });
  state.counters["pairs"] = static_cast<double>(p.size());
}

void BM_fcl_collide(benchmark::State& state, ovoid::bench::FclSolver solver,
                    const std::string& set_name) {
  const FclSet& objects = fcl_objects(set_name);
  count_errors(state, pairs_named(set_name), [&](size_t i) {
    return ovoid::bench::fcl_collide(objects.a[i], objects.b[i], solver);
  });
  time_pairs(state, objects.a.size(), [&](size_t i) {
    return ovoid::bench::fcl_collide(objects.a[i], objects.b[i], solver);
  });
}

// Construction from the raw doubles (centre, quaternion, semi-axes), per ellipsoid.
void BM_construct_ellipsoid(benchmark::State& state) {
  const auto& p = generic_pairs().pairs;
  time_pairs(state, p.size(), [&](size_t i) {
    return Ellipsoid(p[i].a.center(), p[i].a.orientation(), p[i].a.radii()).max_radius();
  });
}

void BM_construct_fcl(benchmark::State& state) {
  const auto& p = generic_pairs().pairs;
  time_pairs(state, p.size(), [&](size_t i) { return ovoid::bench::FclEllipsoid(p[i].a); });
}

void register_all() {
  using ovoid::Method;
  using ovoid::bench::FclSolver;
  auto common = [](benchmark::internal::Benchmark* b) {
    b->Repetitions(kRepetitions)
        ->ReportAggregatesOnly(true)
        ->MinTime(0.1)
        ->Unit(benchmark::kNanosecond);
    b->ComputeStatistics(
        "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
    b->ComputeStatistics(
        "max", [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); });
  };
  for (Method m : {Method::CofactorSturm, Method::CofactorDescartes, Method::RearrangedSturm,
                   Method::RearrangedDescartes}) {
    for (const char* set : {"generic", "near-tangent", "touching"}) {
      common(benchmark::RegisterBenchmark(
          (std::string("thesis/") + ovoid::to_string(m) + "/" + set).c_str(), BM_thesis_variant, m,
          std::string(set)));
    }
  }
  for (const char* set : {"generic", "near-tangent", "touching"}) {
    common(benchmark::RegisterBenchmark((std::string("classify/") + set).c_str(), BM_classify,
                                        std::string(set)));
  }
  for (const char* set : {"generic", "near-tangent", "touching"}) {
    common(benchmark::RegisterBenchmark((std::string("classify_batch/") + set).c_str(),
                                        BM_classify_batch, std::string(set)));
  }
  for (const char* set : {"generic", "near-tangent", "touching"}) {
    common(benchmark::RegisterBenchmark((std::string("classify_columns/") + set).c_str(),
                                        BM_classify_columns, std::string(set)));
  }
  common(benchmark::RegisterBenchmark("classify_columns_build/generic", BM_columns_build));
  // What each escalation level costs on the stress set: classify per kind, with the share of
  // pairs each level decided (counters share_*). No FCL here: its default solver did not return on
  // an internally tangent pair of this kind of set (docs/bench.md).
  for (int k = 0; k < 6; ++k) {
    const std::string set = std::string("stress-") + ovoid::testkit::stress_kind(k);
    common(benchmark::RegisterBenchmark(("classify/" + set).c_str(), BM_classify, set));
  }
  for (const char* set : {"near-tangent", "touching"}) {
    common(benchmark::RegisterBenchmark((std::string("exact_level/") + set).c_str(), BM_exact_level,
                                        std::string(set)));
  }
  for (const char* set : {"generic", "near-tangent"}) {
    common(benchmark::RegisterBenchmark((std::string("contact/") + set).c_str(), BM_contact,
                                        std::string(set)));
  }
  common(benchmark::RegisterBenchmark("pretest/enclosing_spheres_separated/generic",
                                      BM_enclosing_spheres_separated));
  common(benchmark::RegisterBenchmark("pretest/core_spheres_overlap/generic",
                                      BM_core_spheres_overlap));
  common(benchmark::RegisterBenchmark("pretest/boxes_separated/generic", BM_boxes_separated));
  for (const char* set : {"generic", "near-tangent", "touching"}) {
    common(benchmark::RegisterBenchmark((std::string("fcl_collide/libccd/") + set).c_str(),
                                        BM_fcl_collide, FclSolver::Libccd, std::string(set)));
    common(benchmark::RegisterBenchmark((std::string("fcl_collide/indep/") + set).c_str(),
                                        BM_fcl_collide, FclSolver::Indep, std::string(set)));
  }
  common(benchmark::RegisterBenchmark("construct/ellipsoid", BM_construct_ellipsoid));
  common(benchmark::RegisterBenchmark("construct/fcl_object", BM_construct_fcl));
}

// The console reporter, keeping every benchmark's median and mean (CPU time, ns per pair) and
// counters so that the ratios the issue asks for are computed from this run and printed after it.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  // Colour only on a terminal, counters as name=value (the defaults of the console reporter that
  // Google Benchmark would have made itself).
  RatioReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_Color : OO_None) {}
  struct Entry {
    double median_cpu_ns = 0, mean_cpu_ns = 0, median_real_ns = 0;
    benchmark::UserCounters counters;
  };
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Aggregate) continue;
      Entry& e = entries_[r.run_name.function_name];
      if (r.aggregate_name == "median") {
        e.median_cpu_ns = r.GetAdjustedCPUTime();
        e.median_real_ns = r.GetAdjustedRealTime();
        e.counters = r.counters;
      } else if (r.aggregate_name == "mean") {
        e.mean_cpu_ns = r.GetAdjustedCPUTime();
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  const Entry* find(const std::string& name) const {
    const auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }

 private:
  std::map<std::string, Entry> entries_;
};

double counter(const RatioReporter::Entry& e, const std::string& name) {
  const auto it = e.counters.find(name);
  return it == e.counters.end() ? 0 : it->second.value;
}

// The table of issue 2's targets: classify, the fastest thesis variant and FCL on each set, with
// the ratios between their medians (CPU time) measured above.
void print_ratios(const RatioReporter& rep) {
  std::printf(
      "\n| set | classify ns (median) | classify mean | escalated past the double filter | "
      "fastest thesis variant | its ns | classify / it | FCL libccd ns | FCL errors | FCL / "
      "classify | "
      "FCL indep ns | indep errors | indep / classify "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const char* set : {"generic", "near-tangent", "touching"}) {
    const RatioReporter::Entry* c = rep.find(std::string("classify/") + set);
    const RatioReporter::Entry* f = rep.find(std::string("fcl_collide/libccd/") + set);
    const RatioReporter::Entry* g = rep.find(std::string("fcl_collide/indep/") + set);
    if (!c || !f || !g) continue;
    std::string fastest = "-";
    double fastest_ns = 0;
    for (ovoid::Method m : {ovoid::Method::CofactorSturm, ovoid::Method::CofactorDescartes,
                            ovoid::Method::RearrangedSturm, ovoid::Method::RearrangedDescartes}) {
      const RatioReporter::Entry* t =
          rep.find(std::string("thesis/") + ovoid::to_string(m) + "/" + set);
      if (t && (fastest_ns == 0 || t->median_cpu_ns < fastest_ns)) {
        fastest = ovoid::to_string(m);
        fastest_ns = t->median_cpu_ns;
      }
    }
    std::string escalated;
    for (int k = static_cast<int>(ovoid::Decider::DoubleFilter) + 1; k < ovoid::kDeciderCount;
         ++k) {
      const std::string level = ovoid::to_string(static_cast<ovoid::Decider>(k));
      char share[96];
      std::snprintf(share, sizeof share, "%s%s %.2f%%", escalated.empty() ? "" : ", ",
                    level.c_str(), 100 * counter(*c, "share_" + level));
      escalated += share;
    }
    std::printf(
        "| %s | %.1f | %.1f | %s | %s | %.1f | %.2f | %.1f | %.0f | %.3f | %.1f | %.0f | %.3f |\n",
        set, c->median_cpu_ns, c->mean_cpu_ns, escalated.c_str(), fastest.c_str(), fastest_ns,
        fastest_ns > 0 ? c->median_cpu_ns / fastest_ns : 0, f->median_cpu_ns,
        counter(*f, "false_collide") + counter(*f, "false_separate"),
        f->median_cpu_ns / c->median_cpu_ns, g->median_cpu_ns,
        counter(*g, "false_collide") + counter(*g, "false_separate"),
        g->median_cpu_ns / c->median_cpu_ns);
  }
  // Issue 15: the batch (SIMD) classify, on Ellipsoids and on columns, beside the scalar one and
  // FCL, ns a pair.
  std::printf(
      "\n| set | classify_batch on columns ns a pair (median) | classify_batch on Ellipsoids | "
      "errors (columns / Ellipsoids) | scalar classify ns | scalar / columns | FCL libccd ns | "
      "FCL / columns |\n|---|---|---|---|---|---|---|---|\n");
  for (const char* set : {"generic", "near-tangent", "touching"}) {
    const RatioReporter::Entry* columns = rep.find(std::string("classify_columns/") + set);
    const RatioReporter::Entry* batch = rep.find(std::string("classify_batch/") + set);
    const RatioReporter::Entry* c = rep.find(std::string("classify/") + set);
    const RatioReporter::Entry* f = rep.find(std::string("fcl_collide/libccd/") + set);
    if (!columns && !batch) continue;
    auto errors = [](const RatioReporter::Entry* e) {
      return e ? counter(*e, "false_collide") + counter(*e, "false_separate") : 0;
    };
    const double ns = columns ? counter(*columns, "ns_per_pair") : 0;
    std::printf("| %s | %.1f | %.1f | %.0f / %.0f | %.1f | %.2f | %.1f | %.1f |\n", set, ns,
                batch ? counter(*batch, "ns_per_pair") : 0, errors(columns), errors(batch),
                c ? c->median_cpu_ns : 0, c && ns > 0 ? c->median_cpu_ns / ns : 0,
                f ? f->median_cpu_ns : 0, f && ns > 0 ? f->median_cpu_ns / ns : 0);
  }
  if (const RatioReporter::Entry* build = rep.find("classify_columns_build/generic")) {
    std::printf("\nBuilding the columns of both ellipsoids of a pair: %.1f ns a pair (generic).\n",
                counter(*build, "ns_per_pair"));
  }
  // Issue 7: what each escalation level costs, on the stress set by kind.
  bool header = false;
  for (int k = 0; k < 6; ++k) {
    const std::string set = std::string("stress-") + ovoid::testkit::stress_kind(k);
    const RatioReporter::Entry* c = rep.find("classify/" + set);
    if (!c) continue;
    if (!header) {
      std::printf(
          "\n| stress kind | pairs | classify ns (median) | errors | decided by (share of pairs) "
          "|\n|---|---|---|---|---|\n");
      header = true;
    }
    std::string levels;
    for (int d = 0; d < ovoid::kDeciderCount; ++d) {
      const std::string level = ovoid::to_string(static_cast<ovoid::Decider>(d));
      const double share = counter(*c, "share_" + level);
      if (share <= 0) continue;
      char text[96];
      std::snprintf(text, sizeof text, "%s%s %.0f%%", levels.empty() ? "" : ", ", level.c_str(),
                    100 * share);
      levels += text;
    }
    std::printf("| %s | %.0f | %.1f | %.0f | %s |\n", ovoid::testkit::stress_kind(k),
                counter(*c, "pairs"), c->median_cpu_ns,
                counter(*c, "false_collide") + counter(*c, "false_separate"), levels.c_str());
  }
  std::printf(
      "\nns per pair are CPU-time medians of %d repetitions (the machine is shared: wall time is "
      "in the "
      "table above); errors against the exact oracle.\n",
      kRepetitions);
}

}  // namespace

int main(int argc, char** argv) {
  const ovoid::bench::Machine machine = ovoid::bench::this_machine();
  benchmark::AddCustomContext("cpu_model", machine.cpu);
  benchmark::AddCustomContext("os", machine.os);
  benchmark::AddCustomContext("compiler", machine.compiler);
  benchmark::AddCustomContext("build", machine.build);
  benchmark::AddCustomContext("seeds", "generic " + std::to_string(kGenericSeed) +
                                           ", near-tangent " + std::to_string(kNearTangentSeed) +
                                           ", touching " + std::to_string(kTouchingSeed) +
                                           ", stress " + std::to_string(kStressSeed));
  benchmark::AddCustomContext("sets", std::to_string(2 * kGenericPerClass) + " generic, " +
                                          std::to_string(kNearTangentPerEpsilon) +
                                          " near-tangent per ε and side, " +
                                          std::to_string(kTouchingPairs) + " touching, " +
                                          std::to_string(kStressPairsPerKind) +
                                          " stress per kind (labelled by the exact oracle before "
                                          "timing)");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_ratios(reporter);
  benchmark::Shutdown();
  return 0;
}
