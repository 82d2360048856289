// ovoid bench --out DIR [--quick] [--json PATH] — runs the benchmark study program built from
// bench/ (ovoid_bench_study). The peers it compares with (FCL, libccd) are linked into that
// program only, never into `ovoid`; this command checks the options, finds the program and hands
// over to it (its exit code, stdout and stderr become this command's).
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "app/commands.h"
#include "core/error.h"
#include "io/bench_options.h"

namespace ovoid::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kStudyName = "ovoid_bench_study";

}  // namespace

std::vector<fs::path> bench_study_candidates() {
  std::vector<fs::path> c;
  if (const char* env = std::getenv("OVOID_BENCH_STUDY"); env && *env) c.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = exe.parent_path();
    c.push_back(dir / kStudyName);
    c.push_back(dir.parent_path() / "bench" / kStudyName);
    c.push_back(dir.parent_path() / "libexec" / "ovoid" / kStudyName);
  }
  return c;
}

int run_bench(const Args& args) {
  if (!parse_bench_options(args, std::cout)) return 0;
  const std::vector<fs::path> candidates = bench_study_candidates();
  for (const fs::path& p : candidates) {
    if (::access(p.c_str(), X_OK) != 0) continue;
    std::vector<std::string> storage{p.string()};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    std::cout.flush();
    ::execv(p.c_str(), argv.data());
    throw InputError(p.string() + ": cannot run: " + std::strerror(errno));
  }
  std::string looked;
  for (const fs::path& p : candidates) looked += "\n  " + p.string();
  throw InputError(
      std::string("the benchmark program ") + kStudyName +
      " was not built: configure with -DOVOID_BUILD_BENCH=ON (needs libbenchmark-dev, libfcl-dev, "
      "libccd-dev) and build, or set OVOID_BENCH_STUDY; looked for" +
      looked);
}

}  // namespace ovoid::cli
