#include "io/output.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "core/error.h"

namespace ovoid::cli {
namespace {

namespace fs = std::filesystem;

/// The parent folders of `path`, created; their error (if any) explains a failed open.
std::string create_parents(const std::string& path) {
  const fs::path p(path);
  if (!p.has_parent_path()) return "";
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  return ec ? p.parent_path().string() + ": " + ec.message() : "";
}

[[noreturn]] void cannot_open(const std::string& path, const std::string& parents, int error) {
  const std::string why = !parents.empty() ? parents : std::strerror(error);
  throw input_error(path, 0, "", "cannot open for writing (" + why + ")");
}

}  // namespace

void write_text(const std::string& path, const std::string& text) {
  OutputFile(path).write(text);
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (!enabled() || to_stdout()) return;
  const std::string parents = create_parents(path_);
  errno = 0;
  file_.open(path_, std::ios::binary | std::ios::trunc);
  if (!file_) cannot_open(path_, parents, errno);
}

void OutputFile::discard() {
  if (!enabled() || to_stdout()) return;
  file_.close();
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

void OutputFile::write(const std::string& text) {
  if (!enabled()) return;
  if (to_stdout()) {
    std::cout << text << std::flush;
    return;
  }
  file_ << text;
  file_.flush();
  if (!file_) throw input_error(path_, 0, "", "write failed");
}

void prepare_output_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw input_error(dir, 0, "",
                      "cannot create the output folder (" +
                          (ec ? ec.message() : std::string("not a folder")) + ")");
  const fs::path probe = fs::path(dir) / (".ovoid-probe-" + std::to_string(::getpid()));
  {
    std::ofstream out(probe, std::ios::binary);
    if (!out) {
      const int error = errno;
      throw input_error(
          dir, 0, "",
          std::string("cannot write in the output folder (") + std::strerror(error) + ")");
    }
  }
  fs::remove(probe, ec);
}

}  // namespace ovoid::cli
