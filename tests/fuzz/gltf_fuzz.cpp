// Fuzz target: the glTF path of `ovoid check` on arbitrary bytes — ovoid's pre-validation
// (anim/gltf_validate.h: the GLB container, external URIs, nodes, animations and key times),
// assimp's glTF 2 importer, the conversion to skeletons and clips, the rig and the first frames of
// the check loop. Bytes beginning with '{' are written as a .gltf, any other as a .glb, in a
// folder of their own that also holds keys.bin (48 bytes, so that a relative buffer URI can
// resolve) and a sub/ folder; a file ../outside.bin beside that folder must never be read (the
// URI policy: docs/reliability.md). Each input must check (at most 4 frames) or throw InputError
// whose message begins with the file's path — never crash, hang, allocate without bound or throw
// anything else. Seeds: tests/fuzz/corpus/gltf (JSON with data: and file URIs, a GLB).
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

namespace {
namespace fs = std::filesystem;

struct Folder {
  fs::path dir = fs::temp_directory_path() / ("ovoid-fuzz-gltf-" + std::to_string(::getpid()));
  Folder() {
    fs::create_directories(dir / "asset" / "sub");
    std::string keys(48, '\0');
    for (size_t i = 0; i < keys.size(); ++i) keys[i] = static_cast<char>(i * 7);
    std::ofstream(dir / "asset" / "keys.bin", std::ios::binary) << keys;
    std::ofstream(dir / "outside.bin", std::ios::binary) << keys;
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Folder folder;
  const bool json = size > 0 && data[0] == '{';
  const std::string path = (folder.dir / "asset" / (json ? "clip.gltf" : "clip.glb")).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    for (const ovoid::anim::Scene& scene : ovoid::anim::scenes_from_clip(path, "")) {
      const ovoid::anim::SceneCharacter& c = scene.characters.front();
      ovoid::anim::CheckOptions options;
      options.last_frame = std::min(3, c.clip_data.frame_count() - 1);
      const ovoid::anim::CheckResult result = ovoid::anim::check_scene(scene, options);
      if (result.frames < 1 || result.frames > 4) std::abort();
    }
  } catch (const ovoid::InputError& e) {
    const std::string_view what(e.what());
    if (what.substr(0, path.size()) != path && what.substr(0, 2) != "--") std::abort();
  }
  return 0;
}
