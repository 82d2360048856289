// The subcommands of `ovoid`, each in its own file; main.cpp dispatches by name.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace ovoid::cli {

using Args = std::vector<std::string>;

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

}  // namespace ovoid::cli
