// The input boundary as a careless pipeline meets it (issue 17), on the real binary: files the
// tests write themselves, each ending in a clean error (exit 2, file and line named, nothing on
// stdout) or the same answer as the well-formed twin.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;
using ovoid::test::Run;

fs::path temp_dir() {
  return ovoid::test::process_temp_dir("input_cli");
}
fs::path write_file(const std::string& name, const std::string& text) {
  return ovoid::test::write_text_file(temp_dir(), name, text);
}
Run run_ovoid(const std::string& arguments) {
  return ovoid::test::run_ovoid(temp_dir(), arguments);
}

void fails(const std::string& arguments, const std::vector<std::string>& wanted) {
  const Run r = run_ovoid(arguments);
  CAPTURE(arguments, r.err, r.exit_code);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  for (const std::string& w : wanted) CHECK(r.err.find(w) != std::string::npos);
}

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

}  // namespace

// A face indexing a vertex that does not exist: assimp passes the index on, and ovoid's mesh
// builder read past its array (a segfault for 999999, a wrong volume for 7); OFF's accepted both.
TEST_CASE("mesh faces must index vertices of the file", "[cli][input]") {
  fails("fit " + write_file("far.ply", tetra_ply("3 1 2 999999")).string(),
        {"far.ply:17", "not the index of a vertex", "999999"});
  fails("fit " + write_file("near.ply", tetra_ply("3 1 2 7")).string(),
        {"near.ply:17", "not the index of a vertex"});
  fails("fit " + write_file("near.off", tetra_off("3 1 2 99")).string(),
        {"near.off:10", "face 3", "'99'"});
  fails("fit " + write_file("far.off", tetra_off("3 1 2 99999999")).string(),
        {"far.off:10", "'99999999'"});
  CHECK(run_ovoid("fit " + write_file("good.ply", tetra_ply("3 1 2 3")).string()).exit_code == 0);
  CHECK(run_ovoid("fit " + write_file("good.off", tetra_off("3 1 2 3")).string()).exit_code == 0);
}

// A list count of 4e9 made assimp reserve it: std::bad_alloc, no line.
TEST_CASE("a PLY list count larger than its line is an error naming the line", "[cli][input]") {
  fails("fit " + write_file("count.ply", tetra_ply("4000000000 1 2 3")).string(),
        {"count.ply:17", "list count '4000000000'"});
}

// The BVH checks were keyed on the .bvh extension while assimp detects BVH by content: 30,000
// nested joints under clip.txt reached assimp's recursion (a crash).
TEST_CASE("a BVH is validated whatever its name", "[cli][input]") {
  std::string deep = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n";
  for (int i = 1; i < 30000; ++i) deep += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  for (int i = 0; i < 30000; ++i) deep += "}\n";
  deep += "MOTION\nFrames: 1\nFrame Time: 0.5\n0\n";
  fails("check " + write_file("clip.txt", deep).string(), {"clip.txt:", "nested deeper than"});
  fails("fit " + write_file("deep", deep).string(), {"deep:", "nested deeper than"});
  // The same valid clip answers the same under both names (End Sites are not bones).
  const Run bvh =
      run_ovoid("check --json - " + write_file("arm.bvh", two_joint_bvh("Arm")).string());
  const Run txt =
      run_ovoid("check --json - " + write_file("arm.txt", two_joint_bvh("Arm")).string());
  CHECK(bvh.exit_code == txt.exit_code);
  REQUIRE(bvh.exit_code == 0);
  CHECK(comparable(bvh.out) == comparable(txt.out));
}

// Two joints named alike: assimp applied the second's motion to the first.
TEST_CASE("duplicate BVH joint names are an error naming both lines", "[cli][input]") {
  fails("check " + write_file("twice.bvh", two_joint_bvh("Hips")).string(),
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
    const Run r = run_ovoid("check --json - " + write_file(name, text).string());
    CAPTURE(name, r.err);
    CHECK(r.exit_code == 0);
    return r.exit_code == 0 ? comparable(r.out) : nlohmann::json();
  };
  const nlohmann::json want = report("lf.bvh", lf);
  REQUIRE(!want.is_null());
  CHECK(report("bo.bvh", "\xEF\xBB\xBF" + lf) == want);
  CHECK(report("cr.bvh", cr) == want);
}
