// glTF interpolation modes, which assimp 5.2 drops: STEP is honoured from the file's own JSON,
// CUBICSPLINE is reported.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "anim/clip.h"
#include "anim/import.h"
#include "tests/support/temp_files.h"

namespace {

// Two nodes, A and B, each translated from (0,0,0) at t = 0 to (2,0,0) at t = 1: A by a STEP
// sampler, B by a CUBICSPLINE one (zero tangents). Buffer: 2 float times, 2 vec3 values, then
// 2 × (in-tangent, value, out-tangent) vec3 values, base64-embedded.
const char* kGltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0, 1]}],
  "nodes": [{"name": "A"}, {"name": "B", "translation": [0, 1, 0]}],
  "buffers": [{"byteLength": 104, "uri": "data:application/octet-stream;base64,AAAAAAAAgD8AAAAAAAAAAAAAAAAAAABAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAABAAAAAAAAAAAAAAAAAAAAAAAAAAAA="}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 8},
                  {"buffer": 0, "byteOffset": 8, "byteLength": 24},
                  {"buffer": 0, "byteOffset": 32, "byteLength": 72}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
                {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5126, "count": 6, "type": "VEC3"}],
  "animations": [{"name": "move",
                  "samplers": [{"input": 0, "output": 1, "interpolation": "STEP"},
                               {"input": 0, "output": 2, "interpolation": "CUBICSPLINE"}],
                  "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}},
                               {"sampler": 1, "target": {"node": 1, "path": "translation"}}]}]
})";

}  // namespace

TEST_CASE("glTF STEP samplers are honoured and CUBICSPLINE ones are reported", "[anim][gltf]") {
  const std::string path = ovoid::test::TempDir("anim").write("interpolation.gltf", kGltf).string();
  const ovoid::anim::Character c = ovoid::anim::import_character(path);
  REQUIRE(c.clips.size() == 1);
  const ovoid::anim::Clip& clip = c.clips[0];
  const int a = *c.skeleton.find_joint("A");
  REQUIRE(clip.tracks[a].translation.interpolation == ovoid::anim::Interpolation::Step);
  const ovoid::anim::Pose half = ovoid::anim::sample(c.skeleton, clip, 0.5);
  CHECK(half[a].translation.norm() < 1e-12);  // STEP holds the first key until t = 1
  const ovoid::anim::Pose end = ovoid::anim::sample(c.skeleton, clip, 1.0);
  CHECK((end[a].translation - Eigen::Vector3d(2, 0, 0)).norm() < 1e-6);
  REQUIRE(clip.warnings.size() == 1);
  CHECK_THAT(clip.warnings[0], Catch::Matchers::Contains("CUBICSPLINE"));
}
