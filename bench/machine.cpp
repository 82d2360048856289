#include "bench/machine.h"

#include <sys/utsname.h>

#include <fstream>
#include <thread>

namespace ovoid::bench {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, 10, "model name") != 0) continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) break;
    const size_t start = line.find_first_not_of(' ', colon + 1);
    return start == std::string::npos ? "unknown" : line.substr(start);
  }
  return "unknown";
}

std::string compiler() {
#if defined(__clang__)
  return std::string("clang++ ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("g++ ") + __VERSION__;
#else
  return "unknown compiler";
#endif
}

}  // namespace

Machine this_machine() {
  Machine m;
  m.cpu = cpu_model();
  m.cores = static_cast<int>(std::thread::hardware_concurrency());
  utsname u{};
  m.os = uname(&u) == 0 ? std::string(u.sysname) + " " + u.release + " " + u.machine : "unknown";
  m.compiler = compiler();
  m.build = OVOID_BENCH_BUILD;
  return m;
}

std::string describe(const Machine& m) {
  return m.cpu + ", " + std::to_string(m.cores) + " cores, " + m.os + ", " + m.compiler + ", " +
         m.build;
}

}  // namespace ovoid::bench
