// ovoid_bench_study — the run-time-against-error study that `ovoid bench` runs (issue 3; thesis
// ch. 5 reproduced on this machine, with the peers FCL and libccd in the same run on the same
// pairs). Options as `ovoid bench --help` prints them (app/bench_options.h).
//
// Steps: generate the pair sets with fixed seeds and label them by the exact oracle (once); build
// the ellipsoids' FCL objects and polyhedra (construction timed separately); score every method on
// every set in an untimed pass; time the methods (study_methods.h); write DIR/results.csv,
// DIR/summary.md, DIR/*.png and, with --json, the JSON document.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "app/bench_options.h"
#include "app/cli.h"
#include "bench/study_report.h"
#include "core/error.h"

namespace {

using Clock = std::chrono::steady_clock;
using ovoid::bench::StudyMethod;
using ovoid::testkit::PairSet;

// Fixed seeds, printed in every output.
constexpr std::uint32_t kGenericSeed = 52001;
constexpr std::uint32_t kNearTangentSeed = 52002;
constexpr std::uint32_t kTouchingSeed = 52003;
constexpr std::uint32_t kExtremeSeed = 52004;

struct Sizes {
  int generic_per_class;     // thesis §5.1.1: 5,000 colliding and 5,000 separated
  int near_tangent_per_eps;  // pairs per ε and side
  int touching;
  int extreme;
  int repetitions;
};
constexpr Sizes kFull = {5000, 200, 1000, 1000, 15};
constexpr Sizes kQuick = {1000, 20, 300, 300, 7};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int run(const ovoid::cli::BenchOptions& options, const std::string& command) {
  namespace bench = ovoid::bench;
  const Clock::time_point start = Clock::now();
  Sizes sizes = options.quick ? kQuick : kFull;
  bench::StudyRun run;
  run.mode = options.quick ? "quick" : "full";
  if (options.pairs > 0) {
    sizes.generic_per_class = std::max(1, options.pairs / 2);
    const int sides = 2 * static_cast<int>(ovoid::testkit::near_tangent_epsilons().size());
    sizes.near_tangent_per_eps = std::max(1, options.pairs / sides);
    sizes.touching = sizes.extreme = options.pairs;
    run.mode += " (--pairs " + std::to_string(options.pairs) + ")";
  }
  if (options.repetitions > 0) sizes.repetitions = options.repetitions;
  run.machine = bench::this_machine();
  run.command = command;
  run.repetitions = sizes.repetitions;
  run.epsilons = ovoid::testkit::near_tangent_epsilons();

  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  if (!std::filesystem::is_directory(options.out))
    throw ovoid::InputError(options.out + ": cannot create the folder");

  std::cerr << "ovoid bench: " << run.mode << " run on " << bench::describe(run.machine) << '\n';
  std::vector<PairSet> sets;
  auto generate = [&](auto make, const char* what) {
    const Clock::time_point t = Clock::now();
    std::cerr << "ovoid bench: generating and labelling (exact oracle) the " << what << " set..."
              << std::flush;
    sets.push_back(make());
    const double s = seconds_since(t);
    std::cerr << ' ' << sets.back().pairs.size() << " pairs, seed " << sets.back().seed << ", " << s
              << " s\n";
    run.generated.push_back(
        {sets.back().name, sets.back().seed, static_cast<int>(sets.back().pairs.size()), s});
  };
  generate(
      [&] {
        return ovoid::testkit::generic_set(kGenericSeed, sizes.generic_per_class,
                                           sizes.generic_per_class);
      },
      "generic");
  generate(
      [&] {
        return ovoid::testkit::near_tangent_set(kNearTangentSeed, sizes.near_tangent_per_eps);
      },
      "near-tangent");
  generate([&] { return ovoid::testkit::touching_set(kTouchingSeed, sizes.touching); }, "touching");
  generate([&] { return ovoid::testkit::extreme_set(kExtremeSeed, sizes.extreme); }, "extreme");

  // One storage for all pairs; the study's sets are index lists into it.
  std::vector<ovoid::testkit::LabelledPair> all;
  bench::StudySet separated{"generic-separated", {}}, colliding{"generic-colliding", {}},
      whole{"all", {}};
  std::vector<bench::StudySet> by_source;
  for (const PairSet& s : sets) {
    bench::StudySet set{s.name, {}};
    for (const ovoid::testkit::LabelledPair& p : s.pairs) {
      const size_t i = all.size();
      all.push_back(p);
      set.indices.push_back(i);
      whole.indices.push_back(i);
      if (s.name == "generic")
        (ovoid::collides(p.truth) ? colliding : separated).indices.push_back(i);
    }
    by_source.push_back(std::move(set));
  }
  run.sets = {separated, colliding};
  run.sets.insert(run.sets.end(), by_source.begin(), by_source.end());
  run.sets.push_back(whole);

  std::cerr << "ovoid bench: building FCL objects and polyhedra for " << all.size() << " pairs..."
            << std::flush;
  const Clock::time_point t_prepare = Clock::now();
  const bench::PreparedPairs prepared =
      bench::prepare(std::move(all), sizes.repetitions, run.construction);
  run.prepared = &prepared;
  std::cerr << ' ' << seconds_since(t_prepare) << " s\n";

  std::vector<StudyMethod> methods;
  for (int m = 0; m < bench::kStudyMethodCount; ++m) methods.push_back(static_cast<StudyMethod>(m));
  std::cerr << "ovoid bench: timing " << methods.size() << " methods on " << run.sets.size()
            << " sets, " << sizes.repetitions << " repetitions..." << std::flush;
  const Clock::time_point t_time = Clock::now();
  run.results = bench::run_study(prepared, run.sets, methods, sizes.repetitions);
  std::cerr << ' ' << seconds_since(t_time) << " s\n";

  const std::string dir = options.out;
  std::vector<std::string> warnings;
  const std::vector<std::string> pngs = bench::write_plots(run, dir, warnings);
  for (const std::string& w : warnings) std::cerr << "ovoid bench: warning: " << w << '\n';
  run.seconds = seconds_since(start);
  ovoid::cli::write_text(dir + "/results.csv", bench::results_csv(run));
  const std::string summary = bench::summary_markdown(run);
  ovoid::cli::write_text(dir + "/summary.md", summary);
  if (!options.json.empty())
    ovoid::cli::write_text(options.json, bench::results_json(run).dump(2) + "\n");
  if (options.json != "-") std::cout << summary << std::flush;
  std::cerr << "ovoid bench: wrote " << dir << "/results.csv, " << dir << "/summary.md";
  for (const std::string& p : pngs) std::cerr << ", " << dir << '/' << p;
  if (!options.json.empty()) std::cerr << ", " << options.json;
  std::cerr << " in " << run.seconds << " s\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const ovoid::cli::Args args(argv + 1, argv + argc);
  std::string command = "ovoid bench";
  for (const std::string& a : args) command += " " + a;
  try {
    const std::optional<ovoid::cli::BenchOptions> options =
        ovoid::cli::parse_bench_options(args, std::cout);
    if (!options) return 0;
    return run(*options, command);
  } catch (const ovoid::cli::UsageError& e) {
    std::cerr << "ovoid bench: " << e.what() << '\n';
  } catch (const ovoid::InputError& e) {
    std::cerr << "ovoid bench: error: " << e.what() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "ovoid bench: internal error: " << e.what() << '\n';
  }
  return 2;
}
