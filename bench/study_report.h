// The outputs of the benchmark study: results.csv, summary.md, the JSON document and the gnuplot
// plots. Every number written comes from the StudyRun given; the only constants are the thesis's
// own Table 1 figures, quoted (and labelled as such) beside ovoid's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/machine.h"
#include "bench/study_methods.h"

namespace ovoid::bench {

struct GeneratedSet {
  std::string name;
  std::uint32_t seed;
  int pairs;
  double label_seconds;  ///< generation and labelling by the exact oracle
};

struct StudyRun {
  Machine machine;
  std::string command;
  std::string mode;  ///< "full", "quick", or "custom" (--pairs)
  int repetitions = 0;
  std::vector<GeneratedSet> generated;
  /// Pairs left out of a set before timing, and why (e.g. a peer that does not return).
  std::vector<std::string> excluded;
  std::vector<double> epsilons;
  std::vector<StudySet> sets;
  const PreparedPairs* prepared = nullptr;
  std::vector<ConstructionTiming> construction;
  std::vector<MethodResult> results;
  double seconds = 0;  ///< the whole run until the outputs are written
};

std::string results_csv(const StudyRun& run);
std::string summary_markdown(const StudyRun& run);
nlohmann::json results_json(const StudyRun& run);

/// Writes the plot data (.dat) and gnuplot scripts (.gp) into dir and runs gnuplot on them.
/// Returns the PNG file names written; on failure (no gnuplot) a warning is added to `warnings`.
std::vector<std::string> write_plots(const StudyRun& run, const std::string& dir,
                                     std::vector<std::string>& warnings);

}  // namespace ovoid::bench
