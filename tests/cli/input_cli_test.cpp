// The input boundary as a careless pipeline meets it (issue 17), on the real binary: files the
// tests write themselves, each ending in a clean error (exit 2, file and line named, nothing on
// stdout) or the same answer as the well-formed twin.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/cli_checks.h"
#include "tests/support/cli_run.h"
#include "tests/support/small_gltf.h"

namespace {

namespace fs = std::filesystem;
using ovoid::test::fails;
using ovoid::test::Run;

constexpr ovoid::test::CliDir kCli{"input_cli"};

std::string tetra_ply(const std::string& last_face) {
  return "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
         "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n" +
         last_face + "\n";
}

std::string tetra_off(const std::string& last_face) {
  return "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n" + last_face + "\n";
}

/// A two-joint BVH: Hips and a child, `child` its name, 2 frames.
std::string two_joint_bvh(const std::string& child) {
  return "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "  JOINT " +
         child +
         "\n  {\n    OFFSET 0 1 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\nMOTION\nFrames: 2\n"
         "Frame Time: 0.5\n0 0 0 0 0 0\n10 0 0 0 0 0\n";
}

/// The JSON report of `ovoid check`, less what differs between two runs of the same clip under
/// two names (the file, the timings).
nlohmann::json comparable(const std::string& out) {
  nlohmann::json doc = nlohmann::json::parse(out);
  doc.erase("file");
  doc.erase("stats");
  return doc;
}

/// A three-node glTF (a chain "root", "arm", "hand"), "root" and "arm" translated by the animation
/// "wave" at the key times given; the buffer a data: URI (GLB: no URI, the BIN chunk).
nlohmann::json animated_gltf(const std::vector<float>& times, bool glb = false) {
  return ovoid::test::chain_gltf(times, 2, glb);
}

std::string le32(uint32_t v) {
  std::string s(4, '\0');
  std::memcpy(s.data(), &v, 4);
  return s;
}

/// A GLB of doc and bin (glTF 2.0 §4.4), each chunk padded to 4 bytes.
std::string glb(const nlohmann::json& doc, std::string bin) {
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  while (bin.size() % 4) bin += '\0';
  const std::string body = le32(static_cast<uint32_t>(text.size())) + "JSON" + text +
                           le32(static_cast<uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
  return "glTF" + le32(2) + le32(static_cast<uint32_t>(12 + body.size())) + body;
}

void passes(const std::string& arguments) {
  const Run r = kCli.run_capped(arguments);
  CAPTURE(arguments, r.err);
  CHECK(r.exit_code == 0);
}
}  // namespace

// A face indexing a vertex that does not exist: assimp passes the index on, and ovoid's mesh
// builder read past its array (a segfault for 999999, a wrong volume for 7); OFF's accepted both.
TEST_CASE("mesh faces must index vertices of the file", "[cli][input]") {
  fails(kCli, "fit " + kCli.write("far.ply", tetra_ply("3 1 2 999999")).string(),
        {"far.ply:17", "not the index of a vertex", "999999"});
  fails(kCli, "fit " + kCli.write("near.ply", tetra_ply("3 1 2 7")).string(),
        {"near.ply:17", "not the index of a vertex"});
  fails(kCli, "fit " + kCli.write("near.off", tetra_off("3 1 2 99")).string(),
        {"near.off:10", "face 3", "'99'"});
  fails(kCli, "fit " + kCli.write("far.off", tetra_off("3 1 2 99999999")).string(),
        {"far.off:10", "'99999999'"});
  CHECK(kCli.run_capped("fit " + kCli.write("good.ply", tetra_ply("3 1 2 3")).string()).exit_code ==
        0);
  CHECK(kCli.run_capped("fit " + kCli.write("good.off", tetra_off("3 1 2 3")).string()).exit_code ==
        0);
}

// A list count of 4e9 made assimp reserve it: std::bad_alloc, no line.
TEST_CASE("a PLY list count larger than its line is an error naming the line", "[cli][input]") {
  fails(kCli, "fit " + kCli.write("count.ply", tetra_ply("4000000000 1 2 3")).string(),
        {"count.ply:17", "list count '4000000000'"});
}

// The BVH checks were keyed on the .bvh extension while assimp detects BVH by content: 30,000
// nested joints under clip.txt reached assimp's recursion (a crash).
TEST_CASE("a BVH is validated whatever its name", "[cli][input]") {
  std::string deep = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n";
  for (int i = 1; i < 30000; ++i) deep += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  for (int i = 0; i < 30000; ++i) deep += "}\n";
  deep += "MOTION\nFrames: 1\nFrame Time: 0.5\n0\n";
  fails(kCli, "check " + kCli.write("clip.txt", deep).string(),
        {"clip.txt:", "nested deeper than"});
  fails(kCli, "fit " + kCli.write("deep", deep).string(), {"deep:", "nested deeper than"});
  // The same valid clip answers the same under both names (End Sites are not bones).
  const Run bvh =
      kCli.run_capped("check --json - " + kCli.write("arm.bvh", two_joint_bvh("Arm")).string());
  const Run txt =
      kCli.run_capped("check --json - " + kCli.write("arm.txt", two_joint_bvh("Arm")).string());
  CHECK(bvh.exit_code == txt.exit_code);
  REQUIRE(bvh.exit_code == 0);
  CHECK(comparable(bvh.out) == comparable(txt.out));
}

// Two joints named alike: assimp applied the second's motion to the first.
TEST_CASE("duplicate BVH joint names are an error naming both lines", "[cli][input]") {
  fails(kCli, "check " + kCli.write("twice.bvh", two_joint_bvh("Hips")).string(),
        {"twice.bvh:6", "'Hips' is used twice (lines 2 and 6)"});
}

// A BVH with a byte order mark was "expected 'HIERARCHY' (got '???HIERARCHY')"; CR-only line ends
// were "more after the frame time on its line". Both read as their LF twin.
TEST_CASE("a BVH with a UTF-8 byte order mark or CR-only line ends reads as its LF twin",
          "[cli][input]") {
  const std::string lf = two_joint_bvh("Arm");
  std::string cr = lf;
  for (char& c : cr) c = c == '\n' ? '\r' : c;
  const auto report = [](const std::string& name, const std::string& text) {
    const Run r = kCli.run_capped("check --json - " + kCli.write(name, text).string());
    CAPTURE(name, r.err);
    CHECK(r.exit_code == 0);
    return r.exit_code == 0 ? comparable(r.out) : nlohmann::json();
  };
  const nlohmann::json want = report("lf.bvh", lf);
  REQUIRE(!want.is_null());
  CHECK(report("bo.bvh", "\xEF\xBB\xBF" + lf) == want);
  CHECK(report("cr.bvh", cr) == want);
}

// A buffer "uri": "/etc/passwd" or "../../../../etc/passwd" was read as animation data (exit 0).
// External URIs resolve inside the asset's folder, to regular files; data: URIs are checked.
TEST_CASE("glTF external URIs must stay inside the asset's folder", "[cli][input][gltf]") {
  const fs::path folder = kCli.path() / "asset";
  fs::create_directories(folder / "sub");
  const std::string bytes = ovoid::test::key_bytes({0.0f, 0.5f});
  std::ofstream(folder / "keys.bin", std::ios::binary) << bytes;
  const auto with_uri = [&](const std::string& name, const std::string& uri) {
    nlohmann::json doc = animated_gltf({0.0f, 0.5f});
    doc["buffers"][0]["uri"] = uri;
    return kCli.write("asset/" + name, doc.dump()).string();
  };
  passes("check " + with_uri("inside.gltf", "keys.bin"));
  passes("check " + with_uri("inside_dot.gltf", "sub/../keys.bin"));
  fails(kCli, "check " + with_uri("abs.gltf", "/etc/passwd"),
        {"abs.gltf: buffers[0].uri", "'/etc/passwd' is an absolute path"});
  fails(kCli, "check " + with_uri("up.gltf", "../../../../etc/passwd"),
        {"up.gltf: buffers[0].uri", "points outside the asset's folder"});
  fails(kCli, "check " + with_uri("up_pct.gltf", "%2e%2e/%2e%2e/%2e%2e/%2e%2e/etc/passwd"),
        {"up_pct.gltf: buffers[0].uri", "outside the asset's folder"});
  // assimp reads a glTF under any name: the same checks, by content.
  fails(kCli, "check " + with_uri("up.txt", "../../../../etc/passwd"),
        {"up.txt: buffers[0].uri", "points outside the asset's folder"});
  fails(kCli, "check " + with_uri("up", "../../../../etc/passwd"),
        {"up: buffers[0].uri", "points outside the asset's folder"});
  fails(kCli, "check " + with_uri("scheme.gltf", "file:///etc/passwd"),
        {"scheme.gltf: buffers[0].uri", "URI scheme"});
  fails(kCli, "check " + with_uri("dir.gltf", "sub"),
        {"dir.gltf: buffers[0].uri", "not a regular file"});
  std::error_code ec;
  fs::remove(folder / "passwd", ec);
  fs::create_symlink("/etc/passwd", folder / "passwd");
  fails(kCli, "check " + with_uri("link.gltf", "passwd"),
        {"link.gltf: buffers[0].uri", "resolves outside the asset's folder"});
  nlohmann::json image = animated_gltf({0.0f, 0.5f});
  image["images"] = {{{"uri", "/dev/zero"}}};
  fails(kCli, "check " + kCli.write("asset/image.gltf", image.dump()).string(),
        {"image.gltf: images[0].uri", "absolute path"});
  // data: URIs: base64, the payload's length that of the buffer.
  nlohmann::json short_data = animated_gltf({0.0f, 0.5f});
  short_data["buffers"][0]["byteLength"] = 64;
  fails(kCli, "check " + kCli.write("asset/short.gltf", short_data.dump()).string(),
        {"short.gltf: buffers[0].uri", "holds 32 bytes but byteLength is 64"});
  fails(kCli, "check " + with_uri("b64.gltf", "data:application/octet-stream;base64,A*AA"),
        {"b64.gltf: buffers[0].uri", "not valid base64"});
}

// A 1,288-byte .glb whose JSON chunk claimed 0x7ffffff0 bytes took 12 s and 2.1 GB before "No
// suitable reader found". The header and chunks are checked against the file first.
TEST_CASE("GLB header and chunk lengths are checked against the file", "[cli][input][gltf]") {
  const std::vector<float> times = {0.0f, 0.5f};
  const std::string good = glb(animated_gltf(times, true), ovoid::test::key_bytes(times));
  passes("check " + kCli.write("good.glb", good).string());
  std::string huge = good;
  const std::string claim = le32(0x7ffffff0);
  huge.replace(12, 4, claim);
  fails(kCli, "check " + kCli.write("huge.glb", huge).string(),
        {"huge.glb: GLB chunk 0", "length 2147483632 runs past the end of the file"});
  std::string length = good;
  length.replace(8, 4, le32(0x7ffffff0));
  fails(kCli, "check " + kCli.write("length.glb", length).string(),
        {"length.glb: GLB header", "is not the file size"});
  std::string version = good;
  version.replace(4, 4, le32(1));
  fails(kCli, "check " + kCli.write("v1.glb", version).string(),
        {"v1.glb: GLB header", "version 1"});
  std::string odd = good;
  odd.replace(12, 4, le32(static_cast<uint32_t>(good.size() - 20 - 1)));
  fails(kCli, "check " + kCli.write("odd.glb", odd).string(),
        {"odd.glb: GLB chunk 0", "not a multiple of 4"});
  // A GLB under another name is read as a GLB (assimp detects it by its magic).
  fails(kCli, "check " + kCli.write("huge.bin", huge).string(), {"huge.bin: GLB chunk 0"});
}

// Decreasing key times, an out-of-range sampler, "MAGIC" interpolation and children [-1] were
// accepted; a 100,000-node chain crashed assimp's recursion.
TEST_CASE("glTF animations and nodes must be valid", "[cli][input][gltf]") {
  passes("check " + kCli.write("ok.gltf", animated_gltf({0.0f, 0.5f, 1.0f}).dump()).string());
  fails(kCli,
        "check " + kCli.write("equal.gltf", animated_gltf({0.0f, 0.5f, 0.5f}).dump()).string(),
        {"equal.gltf: animations[0] 'wave': channels[0]", "input accessors[0]",
         "key time 2 (0.500000 s) is not after key time 1", "strictly increasing"});
  fails(kCli, "check " + kCli.write("down.gltf", animated_gltf({0.0f, 1.0f, 0.5f}).dump()).string(),
        {"down.gltf: animations[0] 'wave': channels[0]", "key time 2"});
  nlohmann::json sampler = animated_gltf({0.0f, 0.5f});
  sampler["animations"][0]["channels"][0]["sampler"] = 5;
  fails(kCli, "check " + kCli.write("sampler.gltf", sampler.dump()).string(),
        {"sampler.gltf: animations[0] 'wave': channels[0].sampler",
         "5 is not an index of animations[0].samplers (1 entries)"});
  nlohmann::json magic = animated_gltf({0.0f, 0.5f});
  magic["animations"][0]["samplers"][0]["interpolation"] = "MAGIC";
  fails(kCli, "check " + kCli.write("magic.gltf", magic.dump()).string(),
        {"magic.gltf: animations[0] 'wave': samplers[0].interpolation",
         "'MAGIC' is not LINEAR, STEP or CUBICSPLINE"});
  nlohmann::json minus = animated_gltf({0.0f, 0.5f});
  minus["nodes"][0]["children"] = {-1};
  fails(kCli, "check " + kCli.write("minus.gltf", minus.dump()).string(),
        {"minus.gltf: nodes[0].children[0]", "-1 is not an index of nodes (3 entries)"});
  nlohmann::json past = animated_gltf({0.0f, 0.5f});
  past["nodes"][0]["children"] = {7};
  fails(kCli, "check " + kCli.write("past.gltf", past.dump()).string(),
        {"past.gltf: nodes[0].children[0]", "7 is not an index of nodes"});
  nlohmann::json cycle = animated_gltf({0.0f, 0.5f});
  cycle["nodes"][1]["children"] = {0};
  fails(kCli, "check " + kCli.write("cycle.gltf", cycle.dump()).string(),
        {"cycle.gltf: nodes[", "cycle"});
  nlohmann::json chain = animated_gltf({0.0f, 0.5f});
  for (int i = 1; i < 100000; ++i) {
    chain["nodes"][i] = {{"name", "n" + std::to_string(i)}};
    if (i + 1 < 100000) chain["nodes"][i]["children"] = {i + 1};
  }
  fails(kCli, "check " + kCli.write("chain.gltf", chain.dump()).string(),
        {"chain.gltf: nodes[", "nested deeper than 1000 levels"});
}

// `render --all --fps 1e8` on a 0.5 s clip: 5*10^7 frames (under check's 10^8 cap), 3.8 GB in
// 16 s, then std::bad_alloc. render draws at most anim::kMaxRenderFrames (10,000) frames.
TEST_CASE("ovoid render draws at most 10,000 frames", "[cli][input][render]") {
  const std::string clip = kCli.write("render.bvh", two_joint_bvh("Arm")).string();
  const std::string out = (kCli.path() / "render_out").string();
  fails(kCli, "render " + clip + " --out " + out + " --all --fps 1e8",
        {"option '--all': 50000001 frames to draw (frames 0:50000000 at 1e+08 fps)",
         "more than ovoid render draws (10000)", "--frames A:B"});
  CHECK(!fs::exists(out));
  fails(kCli, "render " + clip + " --out " + out + " --frames 0:10000 --fps 1e8",
        {"option '--frames': 10001 frames to draw"});
  passes("render " + clip + " --out " + out + " --all --fps 4");
}
