// The second hostile-input pass (issue 17), on the real binary: runaway work, absurd frame times,
// far-away meshes and placements, tiny pairs drawn. Each input is written by the test; each case
// ends in a clean error (exit 2, the file and line or key named, nothing on stdout, no output file)
// or in the answer known in closed form.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/ellipsoid.h"
#include "tests/support/cli_checks.h"
#include "tests/support/cli_run.h"
#include "tests/support/exact_enclosure.h"
#include "tests/support/small_gltf.h"

namespace {

namespace fs = std::filesystem;
using ovoid::test::fails;
using ovoid::test::Run;

constexpr ovoid::test::CliDir kCli{"hostile_cli"};

/// kCli.write's path as text: every case joins it into a command line.
std::string write_file(const std::string& name, const std::string& text) {
  return kCli.write(name, text).string();
}

/// Hips and a child Arm, 2 frames, the Frame Time as written.
std::string bvh_with_frame_time(const std::string& frame_time) {
  return "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "  JOINT Arm\n  {\n    OFFSET 0 1 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\nMOTION\nFrames: 2\n"
         "Frame Time: " +
         frame_time + "\n0 0 0 0 0 0\n10 0 0 0 0 0\n";
}

/// A three-node chain glTF whose animation translates the root at the key times given (under 1 KB
/// for three keys): the 2*10^6 s clip of the issue.
std::string long_gltf(const std::vector<float>& times) {
  return ovoid::test::chain_gltf(times, 1).dump();
}

/// The unit corner tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1) moved by x0 along x, written
/// with every digit (the offsets are exact in double up to 2^52).
struct Tetra {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::string> rows;  ///< "x y z" as written
};
Tetra tetra_at(const std::string& x0, const std::string& x1) {
  Tetra t;
  const double a = std::stod(x0), b = std::stod(x1);
  t.vertices = {{a, 0, 0}, {b, 0, 0}, {a, 1, 0}, {a, 0, 1}};
  t.rows = {x0 + " 0 0", x1 + " 0 0", x0 + " 1 0", x0 + " 0 1"};
  return t;
}
std::string off_of(const Tetra& t) {
  std::string s = "OFF\n4 4 6\n";
  for (const std::string& r : t.rows) s += r + "\n";
  return s + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}
std::string ply_of(const Tetra& t) {
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
      "property double z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  for (const std::string& r : t.rows) s += r + "\n";
  return s + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}
std::string obj_of(const Tetra& t) {
  std::string s;
  for (const std::string& r : t.rows) s += "v " + r + "\n";
  return s + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
}
std::string stl_of(const Tetra& t) {
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string s = "solid t\n";
  for (const auto& f : faces) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (int k : f) s += "vertex " + t.rows[static_cast<size_t>(k)] + "\n";
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid t\n";
}

/// The ellipsoids of `ovoid fit FILE --method all --json -`; each must hold every vertex of t as
/// written, exactly (rational arithmetic, tests/support/exact_enclosure.h).
void fits_hold(const std::string& file, const Tetra& t) {
  const Run r = kCli.run_capped("fit " + file + " --method all --json -");
  CAPTURE(file, r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  REQUIRE(doc["methods"].size() >= 4);
  for (const nlohmann::json& m : doc["methods"]) {
    const ovoid::Ellipsoid e(
        Eigen::Vector3d(m["center"][0], m["center"][1], m["center"][2]),
        Eigen::Quaterniond(m["rotation"][0], m["rotation"][1], m["rotation"][2], m["rotation"][3]),
        Eigen::Vector3d(m["radii"][0], m["radii"][1], m["radii"][2]));
    CAPTURE(m["method"].get<std::string>());
    CHECK(ovoid::test::count_outside_exactly(e, t.vertices) == 0);
    // An ellipsoid holding the tetrahedron holds more than its volume, 1/6 (a float-rounded
    // mesh at 1e8 merged into a flat one).
    CHECK(m["volume"].get<double>() > 1.0 / 6);
  }
}

/// A scene of the demo clap (two hands that meet) with one character key set.
std::string clap_scene(const std::string& name, const std::string& key_json) {
  const std::string clip = std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_clap.bvh";
  return write_file(name,
                    "{\"version\": 1, \"units\": \"cm\", \"characters\": [{\"name\": \"c\", "
                    "\"clip\": \"" +
                        clip + "\", " + key_json + "}]}");
}

}  // namespace

// A 1 KB glTF with keys up to 2*10^6 s: 6*10^7 frames at 30 fps, under the frame cap (10^8),
// checked for 23 s with one ellipsoid. The work cap (anim/limits.h, kMaxCheckWork) refuses it at
// once, naming the figure and the option.
TEST_CASE("a check whose work passes --max-work is refused at once, naming the figure",
          "[cli][hostile]") {
  const std::string clip = write_file("long.gltf", long_gltf({0.0f, 1.0f, 2e6f}));
  const std::string json = (kCli.path() / "long_report.json").string();
  fails(kCli, "check " + clip + " --json " + json,
        {"long.gltf: 60000001 frames (0:60000000 at 30 fps) x 2 units a frame",
         "about 1.2e+08 units of work, more than --max-work (1e+08", "raise --max-work"});
  CHECK(!fs::exists(json));
  // Within the cap: the same clip's first frames, and the whole clip with the cap raised to what
  // the figure says is needed is accepted by the estimate (checked here on a part only).
  const Run part = kCli.run_capped("check " + clip + " --frames 0:100 --json -");
  CHECK(part.exit_code == 0);
  CHECK(nlohmann::json::parse(part.out)["frames"] == 101);
  fails(kCli, "check " + clip + " --frames 0:100 --max-work 100",
        {"long.gltf: 101 frames (0:100 at 30 fps) x 2 units a frame", "--max-work (100"});
  fails(kCli, "check " + clip + " --max-work 0", {"option '--max-work'", "must be >= 1"});
}

TEST_CASE("a BVH Frame Time outside 1e-6 s to 3600 s is an error naming its line",
          "[cli][hostile]") {
  // 1e39 was read as 25 fps; 1e-300 blamed --fps, which was not given.
  for (const char* t : {"1e39", "1e-300", "3601", "9e-7"}) {
    const std::string clip = write_file(std::string("ft_") + t + ".bvh", bvh_with_frame_time(t));
    CAPTURE(t);
    fails(kCli, "check " + clip,
          {"ft_" + std::string(t) + ".bvh:18: field 'Frame Time'", "must be from 1e-06 s",
           std::string("(got ") + t + ")"});
  }
  const Run ok = kCli.run_capped("check " + write_file("ft_ok.bvh", bvh_with_frame_time("3600")) +
                                 " --json -");
  CHECK(ok.exit_code == 0);
}

// A unit tetrahedron far from the origin: assimp's floats gave q = 1.08 at 1e6, "no triangles" at
// 1e8, "need at least 4 points" at 1e15. OBJ, OFF and ASCII PLY are now read in double, so every
// fit holds the vertices as written (exactly); where double itself cannot hold the mesh (1e15, a
// spacing of 0.125) and where a format goes through assimp's floats (STL), a clear error.
TEST_CASE("far-away meshes are fitted in double or refused with the precision named",
          "[cli][hostile][fit]") {
  for (const auto& at :
       {std::make_pair("1000000", "1000001"), std::make_pair("100000000", "100000001")}) {
    const Tetra t = tetra_at(at.first, at.second);
    const std::string stem = std::string("tetra_") + at.first;
    fits_hold(write_file(stem + ".off", off_of(t)), t);
    fits_hold(write_file(stem + ".ply", ply_of(t)), t);
    fits_hold(write_file(stem + ".obj", obj_of(t)), t);
    fails(kCli, "fit " + write_file(stem + ".stl", stl_of(t)),
          {stem + ".stl: vertices up to", "assimp reads this format in single precision",
           "OBJ, OFF or ASCII PLY"});
  }
  // An ASCII PLY whose vertices lack z went to assimp, which leaked its scene (fuzz_mesh).
  std::string no_z = ply_of(tetra_at("0", "1"));
  no_z.replace(no_z.find("property double z"), 17, "property double w");
  fails(kCli, "fit " + write_file("no_z.ply", no_z),
        {"no_z.ply:3: field 'element vertex': the vertices need scalar properties x, y and z"});
  std::string twice = ply_of(tetra_at("0", "1"));
  twice.replace(twice.find("element vertex"), 0, "format ascii 1.0\n");
  fails(kCli, "fit " + write_file("twice.ply", twice),
        {"twice.ply:3: field 'format': given twice"});
  const Tetra far = tetra_at("1000000000000000", "1000000000000001");
  for (const std::string& file :
       {write_file("tetra_1e15.off", off_of(far)), write_file("tetra_1e15.obj", obj_of(far))}) {
    const std::string json = (kCli.path() / "far_fit.json").string();
    fails(kCli, "fit " + file + " --json " + json,
          {"tetra_1e15.", "double precision rounds them by up to", "move them nearer the origin"});
    CHECK(!fs::exists(json));
  }
}

// A tetrahedron 1e200 across: read in double it was called flat (covariance eigenvalues NaN: the
// squares overflow); through assimp's floats, "coordinate is not finite (got inf 0 0)" as if the
// file said inf.
TEST_CASE("meshes beyond the fits' range are refused with the range named", "[cli][hostile][fit]") {
  const std::string rows = "0 0 0\n1e200 0 0\n0 1e200 0\n0 0 1e200\n";
  fails(kCli,
        "fit " +
            write_file("huge.off", "OFF\n4 4 6\n" + rows + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"),
        {"huge.off: mesh 'huge.off': fit: points: they lie up to 1e+200 from the origin",
         "outside 1e-100 to 1e+100", "rescale the mesh"});
  fails(kCli,
        "fit " + write_file("tiny.off",
                            "OFF\n4 4 6\n0 0 0\n1e-200 0 0\n0 1e-200 0\n0 0 1e-200\n"
                            "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"),
        {"tiny.off: mesh 'tiny.off': fit: points:", "outside 1e-100 to 1e+100"});
  fails(kCli,
        "fit " + write_file("huge.stl",
                            "solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\n"
                            "vertex 1e200 0 0\nvertex 0 1e200 0\nendloop\nendfacet\n"
                            "endsolid t\n"),
        {"huge.stl: mesh 't' vertex 1: coordinate is not finite (got inf 0 0)",
         "single precision: a value beyond 3.4e38 in the file is inf"});
}

TEST_CASE("a scene placement far beyond its ellipsoids' size is an error naming the key",
          "[cli][hostile][scene]") {
  // 1e20 cm: the world centres round to multiples of 16384 cm; both collisions vanished.
  fails(kCli, "check " + clap_scene("far.json", "\"placement\": {\"translation\": [1e20, 0, 0]}"),
        {"far.json: key 'characters[0].placement.translation'", "a translation of 1e+20",
         "place the characters nearer the origin"});
  // 1e6 cm away, the same answer as at the origin.
  const Run near = kCli.run_capped(
      "check " + clap_scene("near.json", "\"placement\": {\"translation\": [1e6, 0, 0]}") +
      " --json -");
  const Run origin =
      kCli.run_capped("check " + clap_scene("origin.json", "\"scale\": 1") + " --json -");
  REQUIRE(near.exit_code == origin.exit_code);
  const nlohmann::json a = nlohmann::json::parse(near.out), b = nlohmann::json::parse(origin.out);
  REQUIRE(a["collisions"].size() == b["collisions"].size());
  CHECK(!a["collisions"].empty());
  for (size_t i = 0; i < a["collisions"].size(); ++i)
    CHECK(a["collisions"][i]["intervals"] == b["collisions"][i]["intervals"]);
}

TEST_CASE("a scene scale outside 1e-9 to 1e9 is an error naming the key", "[cli][hostile][scene]") {
  // --clearance 1e308 was "ellipsoid: semi-axes must be finite" without the option: the boxes
  // grown by it overflow, and every pair is a near miss (the clap still collides: exit 1).
  const Run wide = kCli.run_capped("check " + clap_scene("wide.json", "\"scale\": 1") +
                                   " --clearance 1e308 --json -");
  CHECK(wide.exit_code == 1);
  CHECK(!nlohmann::json::parse(wide.out)["near_misses"].empty());
  // 1e300 printed depth 'inf' with exit 1; 1e-200 an infinite quaternion without the key.
  for (const char* scale : {"1e300", "1e-200"}) {
    CAPTURE(scale);
    fails(kCli,
          "check " + clap_scene(std::string("scale_") + scale + ".json",
                                std::string("\"scale\": ") + scale),
          {"key 'characters[0].scale'", "must be from 1e-09 to 1e+09"});
  }
}

// Spheres of radius 1e-300 at distance 3e-300 (separated) and 1.5e-300 (overlapping): classify
// answers them; render said "render scene: field 'planes.normal' must be non-zero". The pair is
// drawn scaled to a unit size (the relation decided as written).
TEST_CASE("render draws pairs of any finite size", "[cli][hostile][render]") {
  const std::string csv =
      write_file("tiny.csv",
                 "ax,ay,az,aqw,aqx,aqy,aqz,ara,arb,arc,bx,by,bz,bqw,bqx,bqy,bqz,bra,brb,brc\n"
                 "0,0,0,1,0,0,0,1e-300,1e-300,1e-300,3e-300,0,0,1,0,0,0,1e-300,1e-300,1e-300\n"
                 "0,0,0,1,0,0,0,1e-300,1e-300,1e-300,1.5e-300,0,0,1,0,0,0,1e-300,1e-300,1e-300\n"
                 "1e300,0,0,1,0,0,0,1e299,1e299,1e299,1.3e300,0,0,1,0,0,0,1e299,1e299,1e299\n");
  const std::string out = (kCli.path() / "tiny_out").string();
  const Run r = kCli.run_capped("render " + csv + " --out " + out + " --json -");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  REQUIRE(doc["images"].size() == 3);
  CHECK(doc["images"][0]["relation"] == "separated");
  CHECK(doc["images"][1]["relation"] == "overlapping");
  CHECK(doc["images"][2]["relation"] == "separated");
  // Spheres: the contact point lies on the centre line, at 1.5e-300 (file units, mapped back).
  CHECK(doc["images"][0]["contact_point"][0].get<double>() == Approx(1.5e-300).epsilon(1e-9));
  CHECK(doc["images"][0]["scale"].get<double>() == Approx(1.5).epsilon(1e-9));
  for (int k = 1; k <= 3; ++k) CHECK(fs::exists(out + "/pair-00" + std::to_string(k) + ".png"));
}

TEST_CASE("a scene of 6000 ellipsoids is checked within the hostile cases' 4 GB",
          "[cli][hostile][scene]") {
  // Three characters at the per-character limit (2000 ellipsoids: a root and 1999 bones, far
  // apart so that no pair meets): 18 million pairs of ellipsoids. The per-pair state is kept only
  // for the pairs that are candidates somewhere; a few bytes per pair of the index space are all
  // every pair costs (353 bytes a pair once: 12.7 GB here, std::bad_alloc under the 4 GB cap).
  std::string bvh =
      "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation "
      "Yrotation\n";
  const int bones = 1999;
  for (int i = 0; i < bones; ++i) {
    bvh += "  JOINT J" + std::to_string(i) + "\n  {\n    OFFSET " + std::to_string(0.3 * i) +
           " 1 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {\n"
           "      OFFSET 0 5 0\n    }\n  }\n";
  }
  bvh += "}\nMOTION\nFrames: 2\nFrame Time: 0.033333\n";
  for (int f = 0; f < 2; ++f) {
    for (int v = 0; v < 3 * (bones + 1); ++v) bvh += v == 0 ? (f == 0 ? "0" : "5") : " 0";
    bvh += "\n";
  }
  write_file("crowd.bvh", bvh);
  std::string scene = R"({"version": 1, "characters": [)";
  for (int c = 0; c < 3; ++c) {
    scene += std::string(c ? ", " : "") + R"({"name": "c)" + std::to_string(c) +
             R"(", "clip": "crowd.bvh", "placement": {"translation": [0, 0, )" +
             std::to_string(1000 * c) + "]}}";
  }
  scene += "]}";
  const std::string path = write_file("crowd.json", scene);
  const Run run = kCli.run_capped("check " + path + " --json -", 120);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const nlohmann::json report = nlohmann::json::parse(run.out);
  CHECK(report["ellipsoids"] == 6000);
  CHECK(report["collisions"].empty());
}

TEST_CASE("a mesh format under a name assimp does not know is checked by its content first",
          "[cli][hostile]") {
  // assimp detects OFF, PLY and OBJ by content when it knows no importer for the extension; this
  // OFF file (fuzz_bvh_noext's find: 3 of 4 vertex lines, then a face line running into binary
  // bytes) crashed assimp's OFF reader without an extension (AddressSanitizer: SEGV). Named .off
  // it was always refused; now under any name.
  std::string off = "OFF\n4 4 6\n1000000000001 0 0\n1000000 1 0\n1000000 0 1\n3 0 2 1";
  off += std::string(65, '\xff');
  off +=
      "Hips\n{\n OFFSET 0 90 Site\n  {\n   OFFSET 0 20 0\n  }\n }\n}\nMOTION\nFrames 2:\nF\n"
      "3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  for (const char* name : {"bad_face", "bad_face.txt", "bad_face.off"}) {
    CAPTURE(name);
    fails(kCli, "check " + write_file(name, off),
          {std::string(name) + ":7: field 'face 0'", "is not the number of indices"});
  }
}
