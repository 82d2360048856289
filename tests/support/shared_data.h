// Access to the third-party data in ../shared/data (mocap clips, characters, meshes), which may be
// absent. A test that needs it calls shared_data("file"): when the file is missing the test
// process prints why and exits with code 77, which CTest reports as skipped (SKIP_RETURN_CODE 77;
// Debian's Catch2 v2.13 has no SKIP). catch_discover_tests runs each test case in its own process,
// so only that test case is skipped. Label such tests "[data]".
//
// Where the data is looked for: $OVOID_SHARED_DATA, else <source>/../shared/data.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace ovoid::test {

inline constexpr int kSkipExitCode = 77;

inline std::filesystem::path shared_data_dir() {
  if (const char* env = std::getenv("OVOID_SHARED_DATA"); env && *env) return env;
  return std::filesystem::path(OVOID_SOURCE_DIR) / ".." / "shared" / "data";
}

/// The path of a shared data file; skips the calling test (exit 77) when it is absent.
inline std::string shared_data(const std::string& name) {
  const std::filesystem::path p = shared_data_dir() / name;
  if (!std::filesystem::exists(p)) {
    std::cout << "SKIP: shared data file " << p.string() << " is absent (set OVOID_SHARED_DATA)\n";
    std::cout.flush();
    std::exit(kSkipExitCode);
  }
  return p.string();
}

/// How much sparser the slow brute-force comparisons on shared data sample under the address and
/// undefined sanitizers (which run every test 10-30 times slower): the Release run compares every
/// frame; the sanitizer run takes every kSanitizerStride-th, enough to exercise the same code.
#ifdef OVOID_SANITIZED
inline constexpr int kSanitizerStride = 6;
#else
inline constexpr int kSanitizerStride = 1;
#endif

}  // namespace ovoid::test
