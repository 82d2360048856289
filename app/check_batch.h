// `ovoid check PATH...` over many files in one run (DESIGN.md, "The CLI"; issue 15): folders
// searched, the files checked on a pool of threads, each file's text and JSON lines printed in
// input order whatever finished first, so that the output is the same for every --jobs N and each
// file's report is its one-file run's.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "anim/check.h"
#include "io/output.h"

namespace ovoid::cli {

/// The extensions `ovoid check` reads in a folder (lower case): clips and scene files (.json).
/// python/ovoid/batch.py keeps the same list.
const std::vector<std::string>& check_extensions();

/// The files of `paths` in input order: a path that is a folder is replaced by its files with a
/// check_extensions() extension (any case), searched recursively (symbolic links to folders not
/// followed), sorted by path in byte order; any other path is kept as given. Throws InputError
/// naming a folder that holds no such file.
std::vector<std::string> expand_check_paths(const std::vector<std::string>& paths);

/// The stats line `ovoid check` writes on stderr after each report ("ovoid check: N frames in
/// T s (...)"), newline included.
std::string check_stats_text(const anim::CheckResult& result);

struct CheckBatchOptions {
  anim::CheckOptions check;
  bool has_animation = false;  ///< --animation was given (refused for scene files)
  std::string animation;       ///< its value (empty: all)
  int jobs = 1;                ///< worker threads, >= 1
};

/// Checks `files` on `options.jobs` threads. For each file, in input order: its reports' text on
/// text_out and stats lines on stderr, as its one-file run writes them, or for a file that cannot
/// be checked "ovoid check: error: MESSAGE" on stderr; on `lines` (when enabled) one compact JSON
/// report a line (one per animation, each with "file"), or {"error", "file"}. On a terminal,
/// stderr also carries a progress line (files done, rate, ETA); a summary line ends the run.
/// Returns the exit code: 2 if any file failed, else 1 if any collision, else 0.
int run_check_batch(const std::vector<std::string>& files, const CheckBatchOptions& options,
                    std::ostream& text_out, OutputFile& lines);

}  // namespace ovoid::cli
