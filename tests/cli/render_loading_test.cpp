// The GL providers are loaded only when something is drawn: `ovoid check` and `ovoid classify`
// load no GL library at all (neither as a dependency of the binary nor later), while
// `ovoid render` loads its provider on demand. Observed through glibc's loader trace
// (LD_DEBUG=files prints one "file=NAME" line per library the process loads, at start-up or by
// dlopen), so the test watches what the process really maps, not how it was linked.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

/// The folder of the runs below, which watch the loader with their own command line.
constexpr ovoid::test::TempDir kTmp{"render-loading"};

// The libraries the loader reports for `ovoid arguments` (basenames, e.g. "libc.so.6").
std::set<std::string> loaded_libraries(const std::string& arguments, int expected_exit) {
  const fs::path dir = kTmp.path();
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = std::string("LD_DEBUG=files '") + OVOID_EXE + "' " + arguments +
                              " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  CAPTURE(command, ovoid::test::slurp(err).substr(0, 2000));
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == expected_exit);
  std::set<std::string> libraries;
  std::stringstream trace(ovoid::test::slurp(err));
  for (std::string line; std::getline(trace, line);) {
    const std::size_t at = line.find("file=");
    if (at == std::string::npos) continue;
    const std::size_t end = line.find_first_of(" \t;", at);
    const std::string path = line.substr(at + 5, end == std::string::npos ? end : end - at - 5);
    libraries.insert(fs::path(path).filename().string());
  }
  // The trace works here: the C++ runtime is always among the loaded libraries.
  REQUIRE(libraries.count("libstdc++.so.6") == 1);
  return libraries;
}

bool is_gl_library(const std::string& name) {
  for (const char* gl : {"libOSMesa", "libEGL", "libGL", "libGLX", "libgallium", "libLLVM",
                         "libglapi", "libgbm", "_dri.so"}) {
    if (name.find(gl) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("commands that draw nothing load no GL library", "[cli][render]") {
  const fs::path pairs =
      kTmp.write("pairs.csv",
                 "ax,ay,az,aqw,aqx,aqy,aqz,ara,arb,arc,bx,by,bz,bqw,bqx,bqy,bqz,bra,brb,brc\n"
                 "0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2,3\n");
  const std::string clip = std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_clap.json";
  // The clap's hands collide: exit 1.
  const auto [arguments, exit_code] =
      GENERATE_COPY(std::make_pair("check '" + clip + "'", 1),
                    std::make_pair("classify '" + pairs.string() + "'", 0));
  CAPTURE(arguments);
  for (const std::string& library : loaded_libraries(arguments, exit_code)) {
    CAPTURE(library);
    CHECK_FALSE(is_gl_library(library));
  }
}

TEST_CASE("rendering loads the GL provider on demand", "[cli][render]") {
  const fs::path out = kTmp.fresh("frames");
  const std::string clip = std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_clap.json";
  const std::set<std::string> libraries =
      loaded_libraries("render '" + clip + "' --frame 0 --out '" + out.string() + "'", 0);
  bool provider = false;
  for (const std::string& library : libraries) {
    provider = provider || library == "libOSMesa.so.8" || library == "libEGL.so.1";
  }
  CHECK(provider);
  CHECK(fs::exists(out / "frame-00000.png"));
}
