// Fuzz target: the BVH path of `ovoid check` on arbitrary bytes — ovoid's pre-validation of the
// text, assimp's BVH importer, the conversion to a skeleton and clip, the generated rig and the
// first frames of the check loop. The bytes are written to a temporary .bvh file (assimp reads
// files); fuzz_bvh_noext (OVOID_FUZZ_NO_EXTENSION) writes them to a file without an extension, so
// that the format is detected by content, by ovoid (a BVH is one whose text begins with
// HIERARCHY) and by assimp (whatever it recognises: issue 17), through the same entry point. Each
// input must either check (at most 4 frames, to keep runs fast) or throw InputError whose message
// begins with the file's path — never crash, hang, allocate without bound or throw anything else.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "anim/check.h"
#include "anim/scene.h"
#include "core/error.h"

#ifdef OVOID_FUZZ_NO_EXTENSION
static const char* const kSuffix = "-clip";
#else
static const char* const kSuffix = ".bvh";
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  struct TempFile {
    std::string path =
        (fs::temp_directory_path() / ("ovoid-fuzz-" + std::to_string(::getpid()) + kSuffix))
            .string();
    ~TempFile() {
      std::error_code ec;
      fs::remove(path, ec);
    }
  };
  static const TempFile file;
  const std::string& path = file.path;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const ovoid::anim::Scene scene = ovoid::anim::scene_from_clip(path);
    const ovoid::anim::SceneCharacter& c = scene.characters.front();
    if (static_cast<int>(c.clip_data.tracks.size()) != c.character.skeleton.size()) std::abort();
    ovoid::anim::CheckOptions options;
    options.last_frame = std::min(3, c.clip_data.frame_count() - 1);
    const ovoid::anim::CheckResult result = ovoid::anim::check_scene(scene, options);
    if (result.frames < 1 || result.frames > 4) std::abort();
  } catch (const ovoid::InputError& e) {
    const std::string_view what(e.what());
    // Errors from the check loop name the option or the scene (the same path here).
    if (what.substr(0, path.size()) != path && what.substr(0, 2) != "--") std::abort();
  }
  return 0;
}
