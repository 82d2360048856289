// Running the real `ovoid` binary from a CLI test: its exit code, stdout and stderr. Each test
// process gets its own folder under OVOID_TEST_TMP (tests/support/temp_files.h). The including
// target defines OVOID_EXE (the binary) and OVOID_TEST_TMP.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/temp_files.h"

namespace ovoid::test {

struct Run {
  int exit_code;
  std::string out, err;
};

/// Runs `OVOID_EXE arguments` through the shell, stdout and stderr captured in files of `dir`.
/// No ulimit -v: the sanitizer build reserves terabytes of address space for its shadow.
inline Run run_ovoid(const std::filesystem::path& dir, const std::string& arguments) {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = std::string("'") + OVOID_EXE + "' " + arguments + " > '" +
                              out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  return Run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

/// run_ovoid under the limits of the hostile-input cases (issue 17): a 4 GB address space
/// (`ulimit -v 4000000`; not in the sanitizer build, see above) and `seconds` of wall-clock time
/// (`timeout`: exit 124 when it runs past them), so that a runaway case fails its test instead of
/// taking the machine.
inline Run run_ovoid_capped(const std::filesystem::path& dir, const std::string& arguments,
                            int seconds = 60) {
#ifdef OVOID_SANITIZED
  const std::string limit;
#else
  const std::string limit = "ulimit -v 4000000 && ";
#endif
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = limit + "exec timeout " + std::to_string(seconds) + " '" + OVOID_EXE +
                              "' " + arguments + " > '" + out.string() + "' 2> '" + err.string() +
                              "'";
  const int status = std::system(command.c_str());
  return Run{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

/// A CLI test file's TempDir and the runs of the binary in it. A file declares one at namespace
/// scope: `constexpr ovoid::test::CliDir kCli{"check-cli"};`.
class CliDir : public TempDir {
 public:
  explicit constexpr CliDir(const char* prefix) : TempDir(prefix) {}

  /// run_ovoid in path().
  Run run(const std::string& arguments) const { return run_ovoid(path(), arguments); }

  /// run_ovoid_capped in path().
  Run run_capped(const std::string& arguments, int seconds = 60) const {
    return run_ovoid_capped(path(), arguments, seconds);
  }
};

}  // namespace ovoid::test
