// The options of `ovoid bench`, parsed identically by the command and by the benchmark program it
// runs (bench/study.cpp), so that a mistake is reported (exit 2) before anything is measured.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "io/options.h"

namespace ovoid::cli {

struct BenchOptions {
  std::string out;      ///< --out DIR (required)
  bool quick = false;   ///< --quick: smaller sets, fewer repetitions
  std::string json;     ///< --json PATH ('-' = stdout); empty when not asked for
  int pairs = 0;        ///< --pairs N: pairs per set instead of the mode's sizes; 0 = the mode's
  int repetitions = 0;  ///< --repetitions R; 0 = the mode's
};

/// nullopt when --help was asked for (the help is then printed on out). Throws UsageError on an
/// unknown option, a missing --out, or a count that is not a positive integer.
std::optional<BenchOptions> parse_bench_options(const Args& args, std::ostream& out);

}  // namespace ovoid::cli
