// Fuzz target: the scene file reader (anim/scene.cpp) on arbitrary bytes. The bytes are written
// to a scene file beside a small valid clip ("clip.bvh", a hips-spine-two-arms BVH), so that
// mutated scenes that keep a character reach the ellipsoid, extra, ignore and placement code.
// load_scene must either return a scene whose every ellipsoid is valid (finite centre, unit
// rotation, finite radii > 0, a joint of its skeleton) or throw InputError whose message begins
// with the scene's path — never crash, hang or throw anything else.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "anim/scene.h"
#include "core/error.h"

namespace {

namespace fs = std::filesystem;

const char kClip[] =
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 90 0\n CHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Xrotation Yrotation\n"
    " JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "  JOINT LeftArm\n  {\n   OFFSET 25 45 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "   End Site\n   {\n    OFFSET 50 0 0\n   }\n  }\n"
    "  JOINT RightArm\n  {\n   OFFSET -25 45 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "   End Site\n   {\n    OFFSET -50 0 0\n   }\n  }\n }\n}\n"
    "MOTION\nFrames: 2\nFrame Time: 0.1\n"
    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0 -90 0 0 90 0 0\n";

/// A temporary folder holding the clip, removed at exit.
struct Folder {
  fs::path path = fs::temp_directory_path() / ("ovoid-fuzz-scene-" + std::to_string(::getpid()));
  Folder() {
    fs::create_directories(path);
    std::ofstream(path / "clip.bvh", std::ios::binary) << kClip;
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& folder() {
  static const Folder dir;
  return dir.path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = (folder() / "scene.json").string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const ovoid::anim::Scene scene = ovoid::anim::load_scene(path);
    for (const ovoid::anim::SceneCharacter& c : scene.characters) {
      if (!(c.scale > 0) || !std::isfinite(c.scale) || !c.translation.allFinite()) std::abort();
      for (const ovoid::anim::RigEllipsoid& e : c.rig.ellipsoids) {
        if (e.joint < 0 || e.joint >= c.character.skeleton.size()) std::abort();
        if (!e.center.allFinite() || !e.radii.allFinite() || !(e.radii.minCoeff() > 0))
          std::abort();
        if (!(std::abs(e.rotation.norm() - 1) < 1e-12)) std::abort();
      }
    }
  } catch (const ovoid::InputError& e) {
    if (std::string_view(e.what()).substr(0, path.size()) != path) std::abort();
  }
  return 0;
}
