#include "app/assets.h"

#include <cstdlib>
#include <filesystem>

#include "core/error.h"

namespace ovoid::cli {

std::string assets_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("OVOID_ASSETS"); env && *env) return env;
  if (fs::is_directory(OVOID_SOURCE_ASSETS)) return OVOID_SOURCE_ASSETS;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "ovoid" / "assets";
    if (fs::is_directory(installed)) return installed.string();
  }
  throw InputError("cannot find ovoid's assets: set OVOID_ASSETS to the assets/ folder");
}

}  // namespace ovoid::cli
