// ovoid_bench_study — the run-time-against-error study that `ovoid bench` runs (issue 3; thesis
// ch. 5 reproduced on this machine, with the peers FCL and libccd in the same run on the same
// pairs). Options as `ovoid bench --help` prints them (app/bench_options.h).
//
// Steps: generate the pair sets with fixed seeds and label them by the exact oracle (once); build
// the ellipsoids' FCL objects and polyhedra (construction timed separately); score every method on
// every set in an untimed pass; time the methods (study_methods.h); write DIR/results.csv,
// DIR/summary.md, DIR/*.png and, with --json, the JSON document.
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <iostream>

#include "bench/body_study.h"
#include "bench/peers.h"
#include "bench/study_report.h"
#include "core/error.h"
#include "io/bench_options.h"
#include "io/options.h"
#include "io/output.h"

namespace {

using Clock = std::chrono::steady_clock;
using ovoid::bench::StudyMethod;
using ovoid::testkit::PairSet;

// Fixed seeds, printed in every output.
constexpr std::uint32_t kGenericSeed = 52001;
constexpr std::uint32_t kNearTangentSeed = 52002;
constexpr std::uint32_t kTouchingSeed = 52003;
constexpr std::uint32_t kExtremeSeed = 52004;
constexpr std::uint32_t kStressSeed = 52005;
// A peer call on one pair that takes longer than this is taken as not returning (FCL's default
// solver did not return in 15 minutes on an internally tangent stress pair; every other call here
// takes microseconds).
constexpr int kPeerTimeoutSeconds = 2;

struct Sizes {
  int generic_per_class;     // thesis §5.1.1: 5,000 colliding and 5,000 separated
  int near_tangent_per_eps;  // pairs per ε and side
  int touching;
  int extreme;
  int stress;  // testkit::stress_set (issue 7's numerical stress kinds); not part of "all"
  int repetitions;
};
constexpr Sizes kFull = {5000, 200, 1000, 1000, 1002, 15};
constexpr Sizes kQuick = {1000, 20, 300, 300, 300, 7};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The indices of the pairs of `set` on which FCL's collide (either solver) does not return
/// within kPeerTimeoutSeconds. A child process runs the calls in order and reports each pair it
/// finishes through a pipe; when it falls silent for the timeout, the pair it is on is recorded,
/// the child is killed and a new one goes on from the next pair.
std::vector<size_t> pairs_fcl_cannot_finish(const PairSet& set) {
  namespace bench = ovoid::bench;
  std::vector<size_t> stuck;
  size_t next = 0;
  while (next < set.pairs.size()) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    std::cout << std::flush;
    std::cerr << std::flush;
    const pid_t child = ::fork();
    if (child < 0) throw std::runtime_error("fork failed");
    if (child == 0) {
      ::close(fds[0]);
      for (size_t i = next; i < set.pairs.size(); ++i) {
        const bench::FclEllipsoid a(set.pairs[i].a), b(set.pairs[i].b);
        bench::fcl_collide(a, b, bench::FclSolver::Libccd);
        bench::fcl_collide(a, b, bench::FclSolver::Indep);
        const std::uint64_t done = i;
        if (::write(fds[1], &done, sizeof done) != sizeof done) ::_exit(1);
      }
      ::_exit(0);
    }
    ::close(fds[1]);
    size_t finished_up_to = next;  // the first pair not yet reported
    for (;;) {
      pollfd pfd{fds[0], POLLIN, 0};
      const int ready = ::poll(&pfd, 1, kPeerTimeoutSeconds * 1000);
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) {  // silent: the child is stuck on pair finished_up_to
        ::kill(child, SIGKILL);
        stuck.push_back(finished_up_to);
        next = finished_up_to + 1;
        break;
      }
      std::uint64_t done = 0;
      const ssize_t got = ::read(fds[0], &done, sizeof done);
      if (got != static_cast<ssize_t>(sizeof done)) {  // the child has ended
        if (finished_up_to < set.pairs.size()) stuck.push_back(finished_up_to);  // it died there
        next = std::min(finished_up_to + 1, set.pairs.size());
        break;
      }
      finished_up_to = static_cast<size_t>(done) + 1;
    }
    ::close(fds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
  }
  return stuck;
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
    sizes.touching = sizes.extreme = sizes.stress = options.pairs;
    run.mode += " (--pairs " + std::to_string(options.pairs) + ")";
  }
  if (options.repetitions > 0) sizes.repetitions = options.repetitions;
  run.machine = bench::this_machine();
  run.command = command;
  run.repetitions = sizes.repetitions;
  run.epsilons = ovoid::testkit::near_tangent_epsilons();

  // The outputs first: an --out or --json that cannot be written is an error before minutes of
  // measurement, with stdout still empty.
  ovoid::cli::OutputFile json(options.json);
  ovoid::cli::prepare_output_dir(options.out);
  ovoid::cli::OutputFile results_csv(options.out + "/results.csv");
  ovoid::cli::OutputFile summary_md(options.out + "/summary.md");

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
  generate([&] { return ovoid::testkit::stress_set(kStressSeed, sizes.stress); }, "stress");
  {
    // The stress set is timed with every method, FCL included, so pairs on which FCL does not
    // return are found first (in child processes) and left out, with their kind, for all methods.
    PairSet& stress = sets.back();
    std::cerr << "ovoid bench: screening the stress set for pairs FCL does not finish ("
              << kPeerTimeoutSeconds << " s each)..." << std::flush;
    const std::vector<size_t> stuck = pairs_fcl_cannot_finish(stress);
    std::cerr << ' ' << stuck.size() << " found\n";
    for (auto it = stuck.rbegin(); it != stuck.rend(); ++it) {
      run.excluded.push_back("stress pair " + std::to_string(*it) + " (" +
                             ovoid::testkit::stress_kind(static_cast<int>(*it % 6)) +
                             "): FCL's collide did not return within " +
                             std::to_string(kPeerTimeoutSeconds) + " s");
      stress.pairs.erase(stress.pairs.begin() + static_cast<std::ptrdiff_t>(*it));
    }
    std::reverse(run.excluded.begin(), run.excluded.end());
  }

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
      if (s.name != "stress") whole.indices.push_back(i);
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

  // The body itself (body_study.h): per character and animation, ellipsoids only against the skin.
  const int body_repetitions = options.repetitions > 0 ? options.repetitions
                               : options.quick         ? 3
                                                       : 5;
  std::cerr << "ovoid bench: the body study (" << body_repetitions << " checks per animation)\n";
  const bench::BodyStudy body = bench::run_body_study(body_repetitions);

  const std::string dir = options.out;
  std::vector<std::string> warnings;
  const std::vector<std::string> pngs = bench::write_plots(run, dir, warnings);
  for (const std::string& w : warnings) std::cerr << "ovoid bench: warning: " << w << '\n';
  run.seconds = seconds_since(start);
  results_csv.write(bench::results_csv(run));
  const std::string summary = bench::summary_markdown(run) + "\n" + bench::body_markdown(body);
  summary_md.write(summary);
  nlohmann::json doc = bench::results_json(run);
  doc["body"] = bench::body_json(body);
  json.write(doc.dump(2) + "\n");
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
