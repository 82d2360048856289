// The machine a benchmark ran on, as its results name it: CPU model (from /proc/cpuinfo), logical
// cores, operating system (uname) and compiler with the build type.
#pragma once

#include <string>

namespace ovoid::bench {

struct Machine {
  std::string cpu;       ///< e.g. "Intel(R) Xeon(R) Processor"; "unknown" when /proc is absent
  int cores;             ///< logical cores the process may use
  std::string os;        ///< "Linux 6.1.0-... x86_64"
  std::string compiler;  ///< "g++ 12.2.0"
  std::string build;     ///< CMake build type and the project's flags that matter for timing
};

Machine this_machine();

/// "Intel(R) Xeon(R) Processor, 2 cores, Linux ... x86_64, g++ 12.2.0, Release -O3 ..."
std::string describe(const Machine& m);

}  // namespace ovoid::bench
