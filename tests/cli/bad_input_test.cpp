// Issue 7: every input path of `ovoid` — scene JSON, clips (BVH, glTF, FBX), meshes, pair CSV and
// command-line options — against every failure class: missing, empty, truncated, wrong types,
// NaN/Inf, zero/negative radii, degenerate quaternions, unknown joints, clips without frames,
// absurd sizes (10^9 frames, 10^8 vertices declared), binary garbage under a known extension.
// Each case runs the real binary on a file the test writes and asserts: exit code 2, stderr names
// the file (or the option) and the line or field, stdout is empty, and the output file asked for
// (--json or --out) does not exist afterwards.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"bad-input"};

/// Deterministic binary garbage (no "ply"/"HIERARCHY"/"{" magic at the start).
std::string garbage(std::size_t size, std::uint32_t seed) {
  std::string s(size, '\0');
  for (char& c : s) {
    seed = seed * 1664525u + 1013904223u;
    c = static_cast<char>(seed >> 24);
  }
  s[0] = '\x9c';
  return s;
}

const std::string kHierarchy =
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 90 0\n CHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Xrotation Yrotation\n JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation "
    "Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 20 0\n  }\n }\n}\nMOTION\n";  // 16 lines
const std::string kRows = "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 10 0 0 0\n";

std::string bvh(const std::string& motion) {
  return kHierarchy + motion;
}
std::string good_bvh() {
  return bvh("Frames: 2\nFrame Time: 0.1\n" + kRows);
}

std::string scene(const std::string& character_extra, const std::string& top_extra = "") {
  return "{\"version\": 1" + top_extra + ", \"characters\": [{\"clip\": \"good.bvh\"" +
         character_extra + "}]}";
}

const std::string kTetrahedron =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";

std::string ply_header(const std::string& format, long vertices, long faces) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

/// A two-node glTF whose node "arm" is animated by two rotation keys, the buffer given in base64
/// (times 0 and 1 s as float32, then two float32 quaternions x y z w).
std::string animated_gltf(const std::string& base64) {
  return "{\"asset\": {\"version\": \"2.0\"}, \"scene\": 0, \"scenes\": [{\"nodes\": [0]}], "
         "\"nodes\": [{\"name\": \"root\", \"children\": [1]}, {\"name\": \"arm\", "
         "\"translation\": [0, 1, 0]}], \"buffers\": [{\"byteLength\": 40, \"uri\": "
         "\"data:application/octet-stream;base64," +
         base64 +
         "\"}], \"bufferViews\": [{\"buffer\": 0, \"byteLength\": 8}, {\"buffer\": 0, "
         "\"byteOffset\": 8, \"byteLength\": 32}], \"accessors\": [{\"bufferView\": 0, "
         "\"componentType\": 5126, \"count\": 2, \"type\": \"SCALAR\", \"min\": [0], \"max\": "
         "[1]}, {\"bufferView\": 1, \"componentType\": 5126, \"count\": 2, \"type\": \"VEC4\"}], "
         "\"animations\": [{\"name\": \"wave\", \"channels\": [{\"sampler\": 0, \"target\": "
         "{\"node\": 1, \"path\": \"rotation\"}}], \"samplers\": [{\"input\": 0, \"output\": 1, "
         "\"interpolation\": \"LINEAR\"}]}]}";
}

struct Case {
  std::string name;     ///< what is wrong
  std::string command;  ///< check, rig, fit, classify
  std::string file;     ///< written into the temp folder unless `missing`
  std::string content;
  std::vector<std::string> expect;  ///< substrings of stderr (the file, the line or field)
  std::string options = "";         ///< extra command-line options
  bool missing = false;             ///< do not write the file
};

void run_cases(const std::vector<Case>& cases) {
  kCli.write("good.bvh", good_bvh());
  int index = 0;
  for (const Case& c : cases) {
    const fs::path file = c.missing ? kCli.path() / c.file : kCli.write(c.file, c.content);
    const fs::path output = kCli.path() / ("output-" + std::to_string(index++) + ".json");
    const std::string output_option = c.command == "rig" ? " --out '" : " --json '";
    const Run r = kCli.run(c.command + " '" + file.string() + "' " + c.options + output_option +
                           output.string() + "'");
    CAPTURE(c.name, c.command, c.file, r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK_FALSE(fs::exists(output));
    if (c.expect.empty() || c.expect.front().rfind("--", 0) != 0)
      CHECK_THAT(r.err, Catch::Matchers::Contains(c.file));
    for (const std::string& e : c.expect) CHECK_THAT(r.err, Catch::Matchers::Contains(e));
    CHECK_THAT(r.err, !Catch::Matchers::Contains("internal error"));
  }
}

}  // namespace

TEST_CASE("bad scene files: exit 2, file and key named, no output", "[cli][bad-input]") {
  kCli.write("noframes.bvh", bvh("Frames: 0\nFrame Time: 0.1\n"));
  // 1,800 extra ellipsoids on each of six characters: 10,812 in the scene (limit 10,000), and
  // 3,600 on one character (limit 2,000).
  std::string many;
  for (int i = 0; i < 1800; ++i)
    many += std::string(i ? ", " : "") + "{\"bone\": \"Spine\", \"radii\": [1, 1, 1]}";
  std::string crowds = "{\"version\": 1, \"characters\": [";
  for (int c = 0; c < 6; ++c) {
    crowds += std::string(c ? ", " : "") + "{\"name\": \"c" + std::to_string(c) +
              "\", \"clip\": \"good.bvh\", \"extra_ellipsoids\": [" + many + "]}";
  }
  const std::string two_crowds = crowds + "]}";
  const std::string one_crowd =
      scene(", \"extra_ellipsoids\": [" + many + ", " + many + "]");  // 3,600
  std::string deep;
  run_cases({
      {"missing file", "check", "absent.json", "", {"cannot open"}, "", true},
      {"empty file", "check", "empty.json", "", {"not valid JSON", "line 1"}},
      {"truncated", "check", "truncated.json", scene("").substr(0, 40), {"not valid JSON"}},
      {"wrong type", "check", "type.json", scene("", ", \"fps\": \"fast\""), {"key 'fps'"}},
      {"wrong type in a character",
       "check",
       "type2.json",
       scene(", \"scale\": [1]"),
       {"characters[0].scale"}},
      {"Inf (number overflow)",
       "check",
       "inf.json",
       scene("", ", \"fps\": 1e999"),
       {"not valid JSON", "1e999"}},
      {"NaN literal", "check", "nan.json", scene("", ", \"fps\": NaN"), {"not valid JSON"}},
      {"zero radius",
       "check",
       "zero.json",
       scene(", \"ellipsoids\": {\"Spine\": {\"radii\": [1, 0, 1]}}"),
       {"characters[0].ellipsoids.Spine.radii", "> 0"}},
      {"negative radius",
       "check",
       "negative.json",
       scene(", \"extra_ellipsoids\": [{\"bone\": \"Spine\", \"radii\": [1, -2, 1]}]"),
       {"characters[0].extra_ellipsoids[0].radii"}},
      {"subnormal radius",
       "check",
       "subnormal.json",
       scene(", \"ellipsoids\": {\"Spine\": {\"radii\": [1e-320, 1, 1]}}"),
       {"ellipsoids.Spine.radii", "normal double"}},
      {"radii_scale overflowing",
       "rig",
       "overflow.json",
       scene(", \"ellipsoids\": {\"Spine\": {\"radii\": [1e300, 1, 1], \"radii_scale\": [1e300, "
             "1, 1]}}"),
       {"ellipsoids.Spine.radii_scale"}},
      {"zero quaternion",
       "check",
       "quaternion.json",
       scene(", \"placement\": {\"rotation\": [0, 0, 0, 0]}"),
       {"characters[0].placement.rotation", "zero"}},
      {"quaternion of 3 values",
       "rig",
       "quaternion3.json",
       scene(", \"ellipsoids\": {\"Spine\": {\"rotation\": [1, 0, 0]}}"),
       {"ellipsoids.Spine.rotation"}},
      {"unknown joint",
       "check",
       "joint.json",
       scene(", \"ellipsoids\": {\"Neck\": {\"radii\": [1, 1, 1]}}"),
       {"characters[0].ellipsoids.Neck", "no joint named 'Neck'"}},
      {"unknown extra bone",
       "rig",
       "bone.json",
       scene(", \"extra_ellipsoids\": [{\"bone\": \"Tail\", \"radii\": [1, 1, 1]}]"),
       {"extra_ellipsoids[0].bone", "Tail"}},
      {"unknown ignore name",
       "check",
       "ignore.json",
       scene("", ", \"ignore\": [[\"Spine\", \"Tail\"]]"),
       {"ignore[0][1]", "Tail"}},
      {"clip with no frames",
       "check",
       "noframes.json",
       "{\"version\": 1, \"characters\": [{\"clip\": \"noframes.bvh\"}]}",
       {"characters[0].clip", "noframes.bvh:17", "no frames"}},
      {"absurd frame count (fps 10^12)",
       "check",
       "fps.json",
       scene("", ", \"fps\": 1e12"),
       {"more than ovoid checks"}},
      {"placement overflowing the pose (a scale beyond a unit conversion, issue 17)",
       "check",
       "huge.json",
       scene(", \"scale\": 1e308"),
       {"key 'characters[0].scale'", "must be from 1e-09 to 1e+09"}},
      {"absurd size: 3,600 extras in one character",
       "check",
       "crowd.json",
       one_crowd,
       {"characters[0].extra_ellipsoids", "3600 entries"}},
      {"absurd size: 10,812 ellipsoids in a scene",
       "check",
       "crowds.json",
       two_crowds,
       {"10812 ellipsoids", "more than ovoid checks"}},
      {"version 2^32 + 1",
       "check",
       "version.json",
       "{\"version\": 4294967297, \"characters\": [{\"clip\": \"good.bvh\"}]}",
       {"key 'version'"}},
      {"missing clip",
       "check",
       "noclip.json",
       "{\"version\": 1, \"characters\": [{\"clip\": \"absent.bvh\"}]}",
       {"characters[0].clip", "absent.bvh"}},
      {"binary garbage", "check", "garbage.json", garbage(3000, 1), {"not valid JSON"}},
      {"binary garbage, rig", "rig", "garbage2.json", garbage(3000, 2), {"not valid JSON"}},
  });
}

TEST_CASE("bad BVH clips: exit 2, file, line and field named, no output", "[cli][bad-input]") {
  std::string deep = "HIERARCHY\nROOT J0\n{\n";
  for (int i = 1; i <= 1100; ++i) deep += "JOINT J" + std::to_string(i) + "\n{\n";
  run_cases({
      {"missing file", "check", "absent.bvh", "", {"no such file"}, "", true},
      {"empty file", "check", "empty.bvh", "", {"empty.bvh:1", "HIERARCHY"}},
      {"truncated hierarchy",
       "check",
       "cut.bvh",
       good_bvh().substr(0, 150),
       {"cut.bvh:9", "field 'Spine'"}},
      {"truncated motion row",
       "check",
       "cutrow.bvh",
       bvh("Frames: 2\nFrame Time: 0.1\n0 0 0 0 0 0 0 0 0\n0 0 0 0\n"),
       {"cutrow.bvh:20", "field 'frame 1'", "4 values"}},
      {"no MOTION", "check", "nomotion.bvh", kHierarchy, {"nomotion.bvh:17", "Frames"}},
      {"wrong type in a row",
       "check",
       "type.bvh",
       bvh("Frames: 2\nFrame Time: 0.1\n0 0 0 0 0 0 0 0 0\n0 0 x 0 0 10 0 0 0\n"),
       {"type.bvh:20", "Hips.Zposition", "not a number"}},
      {"wrong type in an OFFSET",
       "check",
       "offset.bvh",
       "HIERARCHY\nROOT Hips\n{\n OFFSET 0 ninety 0\n",
       {"offset.bvh:4", "Hips.OFFSET.y"}},
      {"NaN in a row",
       "check",
       "nan.bvh",
       bvh("Frames: 2\nFrame Time: 0.1\n0 0 0 0 0 0 0 0 0\n0 0 0 nan 0 10 0 0 0\n"),
       {"nan.bvh:20", "Hips.Zrotation"}},
      {"Inf in a row",
       "check",
       "inf.bvh",
       bvh("Frames: 2\nFrame Time: 0.1\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 1e400\n"),
       {"inf.bvh:20", "Spine.Yrotation", "not finite"}},
      {"no frames",
       "check",
       "noframes.bvh",
       bvh("Frames: 0\nFrame Time: 0.1\n"),
       {"noframes.bvh:17", "field 'Frames'", "no frames"}},
      {"negative frame count",
       "check",
       "negative.bvh",
       bvh("Frames: -3\nFrame Time: 0.1\n"),
       {"negative.bvh:17", "field 'Frames'"}},
      {"10^9 frames declared, 2 rows",
       "check",
       "billion.bvh",
       bvh("Frames: 1000000000\nFrame Time: 0.1\n" + kRows),
       {"billion.bvh:17", "1000000000 frames but only 2 motion rows"}},
      {"frame time 0",
       "check",
       "time0.bvh",
       bvh("Frames: 2\nFrame Time: 0\n" + kRows),
       {"time0.bvh:18", "Frame Time", "> 0"}},
      {"negative frame time",
       "rig",
       "time-.bvh",
       bvh("Frames: 2\nFrame Time: -0.1\n" + kRows),
       {"time-.bvh:18", "Frame Time"}},
      {"a row on the Frame Time line",
       "check",
       "sameline.bvh",
       bvh("Frames: 1\nFrame Time: 0.1 0 0 0 0 0 0 0 0 0\n"),
       {"sameline.bvh:18", "Frame Time"}},
      {"too many values in a row",
       "check",
       "wide.bvh",
       bvh("Frames: 2\nFrame Time: 0.1\n0 0 0 0 0 0 0 0 0 1 2 3\n0 0 0 0 0 0 0 0 0\n"),
       {"wide.bvh:19", "frame 0", "12 values"}},
      {"10^9 channels declared",
       "check",
       "channels.bvh",
       "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 1000000000 Xposition\n",
       {"channels.bvh:5", "Hips.CHANNELS"}},
      {"unknown channel",
       "check",
       "channel.bvh",
       "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 1 Wrotation\n",
       {"channel.bvh:5", "Wrotation"}},
      {"nesting 1100 deep", "check", "deep.bvh", deep, {"deep.bvh", "nested deeper than 1000"}},
      {"values beyond what the check can use (read in double)",
       "check",
       "far.bvh",
       bvh("Frames: 2\nFrame Time: 0.1\n1e308 1e308 0 0 0 0 0 0 0\n" + kRows),
       {"far.bvh:", "field 'Hips.Xposition'", "beyond 1e+12 file units", "'1e308'"}},
      {"an angle beyond 10^9 degrees",
       "check",
       "turns.bvh",
       bvh("Frames: 2\nFrame Time: 0.1\n0 0 0 2e9 0 0 0 0 0\n" + kRows),
       {"turns.bvh:19:", "field 'Hips.Zrotation'", "beyond 1e+09 degrees"}},
      {"31 digits (assimp throws and leaks)",
       "check",
       "digits.bvh",
       "HIERARCHY\nROOT Hips\n{\n OFFSET 0 1666666666666666666666666666666 0\n",
       {"digits.bvh:4", "Hips.OFFSET.y", "18 digits"}},
      {"brace run into a name (assimp splits it)",
       "check",
       "brace.bvh",
       "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n JOINT }}Spine\n",
       {"brace.bvh:5", "a joint needs a name"}},
      {"binary garbage", "check", "garbage.bvh", garbage(3000, 3), {"garbage.bvh:1", "HIERARCHY"}},
  });
}

TEST_CASE("bad glTF and FBX files: exit 2, file named, no output", "[cli][bad-input]") {
  run_cases({
      {"empty glTF", "check", "empty.gltf", "", {"cannot read"}},
      {"truncated glTF",
       "check",
       "cut.gltf",
       "{\"asset\": {\"version\": \"2.0\"}",
       {"cannot read"}},
      {"10^8 vertices declared",
       "check",
       "huge.gltf",
       "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": 1200000000, \"uri\": "
       "\"data:application/octet-stream;base64,AAAA\"}], \"bufferViews\": [{\"buffer\": 0, "
       "\"byteLength\": 1200000000}], \"accessors\": [{\"bufferView\": 0, \"componentType\": "
       "5126, \"count\": 100000000, \"type\": \"VEC3\"}], \"meshes\": [{\"primitives\": "
       "[{\"attributes\": {\"POSITION\": 0}}]}], \"nodes\": [{\"mesh\": 0}], \"scenes\": "
       "[{\"nodes\": [0]}]}",
       {"huge.gltf: buffers[0].uri", "holds 3 bytes but byteLength is 1200000000"}},
      {"binary garbage .glb",
       "check",
       "garbage.glb",
       garbage(3000, 4),
       {"garbage.glb: GLB header", "the magic is not 'glTF'"}},
      {"truncated .glb header",
       "check",
       "cut.glb",
       std::string("glTF\x02\0\0\0\xff\xff\xff\x7f", 12),
       {"cut.glb: GLB header", "length 2147483647 is not the file size (12 bytes)"}},
      {"zero quaternion key",
       "check",
       "zeroq.gltf",
       animated_gltf("AAAAAAAAgD8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAACAPw=="),
       {"animation 'wave'", "channel 'arm'", "rotation key 0", "zero"}},
      {"NaN quaternion key",
       "check",
       "nanq.gltf",
       animated_gltf("AAAAAAAAgD8AAMB/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAAAAAACAPw=="),
       {"channel 'arm'", "rotation key 0", "not finite"}},
      {"binary garbage .fbx", "check", "garbage.fbx", garbage(3000, 5), {"cannot read"}},
  });
}

TEST_CASE("bad meshes for fit: exit 2, file and line or vertex named, no output",
          "[cli][bad-input]") {
  run_cases({
      {"missing file", "fit", "absent.obj", "", {"no such file"}, "", true},
      {"empty OBJ", "fit", "empty.obj", "", {"cannot read the mesh"}},
      {"OBJ without faces", "fit", "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", {"no triangles"}},
      {"OBJ face index out of range",
       "fit",
       "index.obj",
       "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
       {"index.obj:4", "f corner 3", "not the index of a vertex"}},
      {"wrong type in an OBJ vertex",
       "fit",
       "type.obj",
       "v 0 0 0\nv a b c\nv 0 1 0\nf 1 2 3\n",
       {"type.obj:2", "v.x", "not a number"}},
      {"NaN vertex",
       "fit",
       "nan.obj",
       "v 0 0 0\nv nan 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n",
       {"vertex 1", "not finite"}},
      {"Inf vertex",
       "fit",
       "inf.obj",
       "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n",
       {"not finite"}},
      {"flat mesh (degenerate)",
       "fit",
       "flat.obj",
       "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 3 4\n",
       {"coplanar"}},
      {"ASCII PLY declaring 10^8 vertices",
       "fit",
       "huge.ply",
       ply_header("ascii", 100000000, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       {"huge.ply:3", "element vertex", "100000000"}},
      {"binary PLY declaring 10^8 vertices",
       "fit",
       "hugebin.ply",
       ply_header("binary_little_endian", 100000000, 1),
       {"hugebin.ply:3", "element vertex"}},
      {"ASCII PLY declaring 10^8 faces",
       "fit",
       "faces.ply",
       ply_header("ascii", 3, 100000000) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       {"faces.ply:7", "element face"}},
      {"PLY with a bad count",
       "fit",
       "count.ply",
       ply_header("ascii", 3, 1).replace(36, 1, "x"),
       {"count.ply:3", "element vertex"}},
      {"truncated PLY header",
       "fit",
       "cut.ply",
       ply_header("ascii", 3, 1).substr(0, 60),
       {"cut.ply", "end_header"}},
      {"OFF declaring 10^8 vertices",
       "fit",
       "huge.off",
       "OFF\n100000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       {"huge.off:2", "counts"}},
      {"binary garbage .obj", "fit", "garbage.obj", garbage(3000, 6), {"garbage.obj"}},
      {"binary garbage .ply", "fit", "garbage.ply", garbage(3000, 7), {"cannot read the mesh"}},
      {"binary garbage .stl", "fit", "garbage.stl", garbage(3000, 8), {"cannot read the mesh"}},
      {"STL declaring 10^8 triangles",
       "fit",
       "huge.stl",
       std::string(80, ' ') + std::string("\x00\xe1\xf5\x05", 4) + std::string(100, '\0'),
       {"cannot read the mesh"}},
  });
}

TEST_CASE("bad options: exit 2, the option named, no output", "[cli][bad-input]") {
  kCli.write("tetrahedron.obj", kTetrahedron);
  kCli.write("pairs.csv",
             "ax,ay,az,aqw,aqx,aqy,aqz,ara,arb,arc,bx,by,bz,bqw,bqx,bqy,bqz,bra,brb,brc\n"
             "0,0,0,1,0,0,0,1,1,1,2,0,0,1,0,0,0,1,1,1\n");
  const std::string clip = good_bvh();
  run_cases({
      {"--fps NaN", "check", "good.bvh", clip, {"--fps"}, "--fps nan"},
      {"--fps Inf", "check", "good.bvh", clip, {"--fps"}, "--fps inf"},
      {"--fps negative", "check", "good.bvh", clip, {"--fps", "> 0"}, "--fps -30"},
      {"--fps absurd (10^12 frames)",
       "check",
       "good.bvh",
       clip,
       {"more than ovoid checks"},
       "--fps 1e13"},
      {"--fps not a number", "check", "good.bvh", clip, {"--fps", "'thirty'"}, "--fps thirty"},
      {"--frames reversed", "check", "good.bvh", clip, {"--frames"}, "--frames 1:0"},
      {"--frames past the end", "check", "good.bvh", clip, {"--frames", "outside"}, "--frames 0:5"},
      {"--frames overflowing int",
       "check",
       "good.bvh",
       clip,
       {"--frames"},
       "--frames 0:99999999999"},
      {"--clearance NaN", "check", "good.bvh", clip, {"--clearance"}, "--clearance nan"},
      {"--clearance zero", "check", "good.bvh", clip, {"--clearance"}, "--clearance 0"},
      {"unknown option", "check", "good.bvh", clip, {"--colour"}, "--colour red"},
      {"option given twice", "check", "good.bvh", clip, {"--fps", "twice"}, "--fps 1 --fps 2"},
      {"unknown fit method",
       "fit",
       "tetrahedron.obj",
       kTetrahedron,
       {"--method", "'best'"},
       "--method best"},
      {"unknown classify method",
       "classify",
       "pairs.csv",
       "",
       {"--method", "guess"},
       "--method guess"},
      {"NaN in the pair CSV",
       "classify",
       "nan.csv",
       "ax,ay,az,aqw,aqx,aqy,aqz,ara,arb,arc,bx,by,bz,bqw,bqx,bqy,bqz,bra,brb,brc\n"
       "0,0,0,1,0,0,0,1,1,nan,2,0,0,1,0,0,0,1,1,1\n",
       {"nan.csv:2", "arc"}},
  });
  // rig without --out, and a --json path that cannot be written: nothing on stdout either.
  const fs::path good = kCli.path() / "good.bvh";
  const Run rig = kCli.run("rig '" + good.string() + "'");
  CHECK(rig.exit_code == 2);
  CHECK_THAT(rig.err, Catch::Matchers::Contains("--out"));
  const fs::path tetrahedron = kCli.path() / "tetrahedron.obj";
  const Run fit = kCli.run("fit '" + tetrahedron.string() + "' --json /proc/ovoid/fit.json");
  CHECK(fit.exit_code == 2);
  CHECK(fit.out.empty());
  CHECK_THAT(fit.err, Catch::Matchers::Contains("/proc/ovoid/fit.json"));
}
