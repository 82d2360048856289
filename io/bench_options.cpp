#include "io/bench_options.h"

namespace ovoid::cli {

namespace {

int positive_count(const std::string& option, const std::string& text, int max) {
  const std::optional<long> v = parse_integer(text, 1, max);
  if (!v) throw option_error(option, "expected an integer from 1 to " + std::to_string(max), text);
  return static_cast<int>(*v);
}

}  // namespace

std::optional<BenchOptions> parse_bench_options(const Args& args, std::ostream& out) {
  ArgParser parser(
      "bench", "--out DIR [--quick] [--json PATH] [--pairs N] [--repetitions R]",
      "Runs the benchmark study (thesis ch. 5 reproduced): the four thesis variants, certified\n"
      "classify, the contact function, FCL's collide (libccd and indep solvers), libccd's GJK on\n"
      "polyhedra with 6, 50 and 170 vertices, enclosing spheres, core spheres and boxes, on the\n"
      "generic, near-tangent, exactly touching and extreme pair sets labelled by the exact "
      "oracle.\n"
      "Writes DIR/results.csv, DIR/summary.md and DIR/*.png (gnuplot); prints the summary on "
      "stdout\n"
      "and progress on stderr. The full run needs about 21 s of CPU time, --quick about 4 s\n"
      "(wall time: 80 s and 13 s on a busy 2-core machine).\n"
      "Needs the benchmark program ovoid_bench_study (built with -DOVOID_BUILD_BENCH=ON).");
  parser.option("--out", "DIR", "folder for results.csv, summary.md and the plots (created)");
  parser.flag("--quick", "smaller sets and fewer repetitions");
  parser.option("--json", "PATH", "also write the results as JSON ('-' for stdout)");
  parser.option("--pairs", "N",
                "pairs per set instead of the mode's sizes (tests use a few dozen)");
  parser.option("--repetitions", "R", "timed repetitions per method and set (median, min, max)");
  if (!parser.parse(args, out)) return std::nullopt;
  BenchOptions o;
  o.out = parser.required("--out");
  o.quick = parser.has("--quick");
  o.json = parser.value("--json");
  if (parser.has("--json") && o.json.empty()) throw option_error("--json", "empty path");
  if (parser.has("--pairs")) o.pairs = positive_count("--pairs", parser.value("--pairs"), 1000000);
  if (parser.has("--repetitions"))
    o.repetitions = positive_count("--repetitions", parser.value("--repetitions"), 1000);
  return o;
}

}  // namespace ovoid::cli
