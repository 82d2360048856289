// A test process's own folder under OVOID_TEST_TMP, and the files a test writes there and reads
// back. ctest runs each test case in its own process, in parallel: the folder's name holds the
// process id, so that no two runs share one. The including target defines OVOID_TEST_TMP.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ovoid::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// OVOID_TEST_TMP/<prefix>-<pid>, created.
inline std::filesystem::path process_temp_dir(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::path(OVOID_TEST_TMP) / (prefix + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_text_file(const std::filesystem::path& dir,
                                             const std::string& name, const std::string& text) {
  const std::filesystem::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/// One test file's folder, OVOID_TEST_TMP/<prefix>-<pid> (process_temp_dir). Each call makes the
/// folder again, so a test may remove it. A file declares one at namespace scope:
/// `constexpr ovoid::test::TempDir kTmp{"scene"};`.
class TempDir {
 public:
  explicit constexpr TempDir(const char* prefix) : prefix_(prefix) {}

  /// The folder, created.
  std::filesystem::path path() const { return process_temp_dir(prefix_); }

  /// path()/name holding `text`.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    return write_text_file(path(), name, text);
  }

  /// path()/name, removed (with all it holds) and not made again.
  std::filesystem::path fresh(const std::string& name) const {
    const std::filesystem::path dir = path() / name;
    std::filesystem::remove_all(dir);
    return dir;
  }

 private:
  const char* prefix_;
};

}  // namespace ovoid::test
