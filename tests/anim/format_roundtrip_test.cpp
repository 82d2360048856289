// The clip formats no shared test file covers, through a round trip: a shipped BVH clip is read by
// assimp and written by assimp's own exporters as ASCII FBX and binary glTF 2.0; ovoid then imports
// each written file through its normal path (anim/import.h), and every joint present in both must
// follow the same world trajectory as in the BVH (same clip length and frame times, positions
// within float precision). What this checks is ovoid's side: ticks per second and time units, the
// composition of node transforms, and that FBX's pivot nodes and the exporters' extra roots stay
// out of the way. Collada and binary FBX: assimp 5.2 cannot read back the Collada it writes
// ("Unable to resolve library reference ...-input") nor its binary FBX ("FBX-Tokenize ... block
// offset is out of range"); ovoid must then report an error naming the file, and the same motion if
// it reads.
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <catch2/catch.hpp>
#include <filesystem>
#include <memory>
#include <string>

#include "anim/clip.h"
#include "anim/import.h"
#include "anim/skeleton.h"
#include "core/error.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
using ovoid::anim::Character;

const std::string kClip = std::string(OVOID_ASSETS_DIR) + "/clips/demo_arm_swing.bvh";

/// Writes kClip through assimp's exporter `format` into the test's temporary folder.
std::string export_clip(const std::string& format, const std::string& file_name) {
  const fs::path dir = ovoid::test::process_temp_dir("roundtrip");
  Assimp::Importer importer;
  REQUIRE(importer.ReadFile(kClip, 0) != nullptr);
  // assimp's FBX exporter writes the children of the scene's root node, not the root itself (the
  // root is FBX's implicit "RootNode"): a BVH's root joint, the hips, with its animation, would be
  // lost. So the scene gets a plain root above the hips before it is written.
  std::unique_ptr<aiScene> scene(importer.GetOrphanedScene());
  auto* root = new aiNode("Scene");
  root->mNumChildren = 1;
  root->mChildren = new aiNode* [1] { scene->mRootNode };
  scene->mRootNode->mParent = root;
  scene->mRootNode = root;
  // assimp 5.2's FBX exporter also writes key times in ticks as if they were seconds (a BVH at
  // 30 frames per second became 60 s long, and its importer then kept the first 3 s): key times
  // are put in seconds (1 tick per second) before writing, which changes nothing in the motion.
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    aiAnimation& animation = *scene->mAnimations[a];
    const double tps = animation.mTicksPerSecond > 0 ? animation.mTicksPerSecond : 25.0;
    for (unsigned c = 0; c < animation.mNumChannels; ++c) {
      aiNodeAnim& channel = *animation.mChannels[c];
      for (unsigned k = 0; k < channel.mNumPositionKeys; ++k) channel.mPositionKeys[k].mTime /= tps;
      for (unsigned k = 0; k < channel.mNumRotationKeys; ++k) channel.mRotationKeys[k].mTime /= tps;
      for (unsigned k = 0; k < channel.mNumScalingKeys; ++k) channel.mScalingKeys[k].mTime /= tps;
    }
    animation.mDuration /= tps;
    animation.mTicksPerSecond = 1.0;
  }
  Assimp::Exporter exporter;
  const std::string out = (dir / file_name).string();
  INFO(exporter.GetErrorString());
  REQUIRE(exporter.Export(scene.get(), format, out) == aiReturn_SUCCESS);
  return out;
}

std::vector<Eigen::Affine3d> world_at(const Character& c, double t) {
  return ovoid::anim::forward_kinematics(c.skeleton,
                                         ovoid::anim::sample(c.skeleton, c.clips.at(0), t));
}

// assimp keeps keys and offsets in float (ai_real); the demo clip spans about 2 units, and an
// exporter writes floats in decimal: positions agree to a few float ulps of the clip's size.
constexpr double kTolerance = 1e-4;

void require_same_motion(const Character& bvh, const Character& other) {
  REQUIRE(!other.clips.empty());
  const ovoid::anim::Clip& a = bvh.clips.at(0);
  const ovoid::anim::Clip& b = other.clips.at(0);
  CAPTURE(a.duration, b.duration, a.fps, b.fps);
  REQUIRE(b.duration == Approx(a.duration).epsilon(1e-6));
  REQUIRE(b.fps == Approx(a.fps).epsilon(1e-6));
  REQUIRE(b.frame_count() == a.frame_count());
  int compared = 0;
  for (int f = 0; f < a.frame_count(); f += 5) {
    const double t = f / a.fps;
    const std::vector<Eigen::Affine3d> wa = world_at(bvh, t), wb = world_at(other, t);
    for (int j = 0; j < bvh.skeleton.size(); ++j) {
      const std::string& name = bvh.skeleton.joints[j].name;
      const std::optional<int> k = other.skeleton.find_joint(name);
      if (!k) continue;
      CAPTURE(name, t, wa[j].translation().transpose(), wb[*k].translation().transpose());
      REQUIRE((wa[j].translation() - wb[*k].translation()).norm() < kTolerance);
      ++compared;
    }
  }
  // Every BVH joint that is not an end site must be found again by name.
  int joints = 0;
  for (int j = 0; j < bvh.skeleton.size(); ++j) {
    if (bvh.is_end_site[j]) continue;
    ++joints;
    CAPTURE(bvh.skeleton.joints[j].name);
    REQUIRE(other.skeleton.find_joint(bvh.skeleton.joints[j].name));
  }
  REQUIRE(compared >= joints);
}

}  // namespace

TEST_CASE("a BVH clip written as ASCII FBX by assimp imports with the same motion", "[anim][fbx]") {
  const Character bvh = ovoid::anim::import_character(kClip);
  const Character fbx = ovoid::anim::import_character(export_clip("fbxa", "arm_swing.fbx"));
  require_same_motion(bvh, fbx);
}

TEST_CASE("a BVH clip written as binary glTF by assimp imports with the same motion",
          "[anim][gltf]") {
  const Character bvh = ovoid::anim::import_character(kClip);
  const Character glb = ovoid::anim::import_character(export_clip("glb2", "arm_swing.glb"));
  require_same_motion(bvh, glb);
}

TEST_CASE("Collada and binary FBX from assimp: the same motion, or an error naming the file",
          "[anim][fbx][collada]") {
  // assimp 5.2 cannot read these back (see the top of the file); a later assimp may. Either way
  // ovoid must not crash nor return a different motion.
  const Character bvh = ovoid::anim::import_character(kClip);
  for (const auto& [format, name] :
       {std::pair<std::string, std::string>{"collada", "arm.dae"}, {"fbx", "arm_binary.fbx"}}) {
    const std::string path = export_clip(format, name);
    CAPTURE(format);
    bool read = false;
    Character other;
    try {
      other = ovoid::anim::import_character(path);
      read = true;
    } catch (const ovoid::InputError& e) {
      REQUIRE_THAT(e.what(), Catch::Matchers::Contains(name));
    }
    if (read) require_same_motion(bvh, other);
  }
}
