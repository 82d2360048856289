// The subcommands of `ovoid`, each in its own file; main.cpp dispatches by name.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "io/options.h"

namespace ovoid::cli {

int run_bench(const Args& args);     // bench_cmd.cpp
int run_classify(const Args& args);  // classify_cmd.cpp
int run_demo(const Args& args);      // demo_cmd.cpp
int run_check(const Args& args);     // check_cmd.cpp
int run_rig(const Args& args);       // rig_cmd.cpp
int run_fit(const Args& args);       // fit_cmd.cpp
int run_render(const Args& args);    // render_cmd.cpp
/// run_render with its stdout lines ('FILE STATE') written to `out` (the demo sends them to
/// stderr).
int run_render_to(const Args& args, std::ostream& out);  // render_cmd.cpp
int run_figures(const Args& args);                       // figures_cmd.cpp
int run_diff(const Args& args);                          // diff_cmd.cpp

/// Where `ovoid bench` looks for the study program ovoid_bench_study, in order:
/// $OVOID_BENCH_STUDY, beside this binary, the build tree's bench/ folder (this binary in app/),
/// the installed libexec/ovoid folder (this binary in bin/). bench_cmd.cpp; figures_cmd.cpp
/// finds the study's plots through it.
std::vector<std::filesystem::path> bench_study_candidates();

}  // namespace ovoid::cli
