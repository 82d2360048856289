// Outputs are opened before anything is printed (issue 11, defect 7): a --json or --out that
// cannot be written is an error (exit 2) naming the path while stdout is still empty; and bad
// input creates no output file. On the real binary.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "io/pairs_csv.h"
#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;

constexpr ovoid::test::CliDir kCli{"outputs-cli"};

/// A path under a regular file: no folder can be made there, even as root.
std::string unwritable(const std::string& name) {
  return (kCli.write("blocker", "a file, not a folder\n") / name).string();
}

const std::string kPairs = ovoid::cli::pairs_csv_header() +
                           "\n0,0,0,1,0,0,0,1,1,1, 5,0,0,1,0,0,0,1,2,3\n"
                           "0,0,0,1,0,0,0,1,1,1, 1.5,0,0,1,0,0,0,1,1,1\n";

void fails_before_printing(const std::string& arguments, const std::string& path) {
  CAPTURE(arguments);
  const Run r = kCli.run(arguments);
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Matchers::Contains(path));
  CHECK_THAT(r.err, !Catch::Matchers::Contains("internal error"));
}

}  // namespace

TEST_CASE("an output that cannot be written is an error before anything is printed",
          "[cli][outputs]") {
  const std::string clip = std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_walk.bvh";
  SECTION("classify --json") {
    // Before, the words went to stdout and then the JSON failed (exit 2).
    const std::string json = unwritable("x.json");
    fails_before_printing("classify --json " + json + " " + kCli.write("p.csv", kPairs).string(),
                          json);
  }
  SECTION("check --json and --dump-joints") {
    const std::string json = unwritable("report.json");
    fails_before_printing("check " + clip + " --json " + json, json);
    const std::string dump = unwritable("joints.csv");
    fails_before_printing("check " + clip + " --dump-joints " + dump, dump);
  }
  SECTION("demo --out") {
    // Before, the certified words went to stdout and then classify.txt failed.
    const std::string out = unwritable("demo");
    fails_before_printing("demo --out " + out, out);
  }
  SECTION("rig --out") {
    const std::string out = unwritable("scene.json");
    fails_before_printing("rig " + clip + " --out " + out, out);
  }
}

TEST_CASE("a check that fails after its outputs are opened leaves no output file",
          "[cli][outputs]") {
  const std::string clip = std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_walk.bvh";
  const fs::path json = kCli.path() / "late.json";
  const Run r = kCli.run("check " + clip + " --frames 0:100000 --json " + json.string());
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains("--frames"));
  CHECK_FALSE(fs::exists(json));
}

TEST_CASE("bad input creates no output file", "[cli][outputs]") {
  // Opening outputs first must not come before validating the input.
  const fs::path json = kCli.path() / "never.json";
  fs::remove(json);
  const Run r =
      kCli.run("classify --json " + json.string() + " " +
               kCli.write("bad.csv", ovoid::cli::pairs_csv_header() + "\n1,2\n").string());
  CHECK(r.exit_code == 2);
  CHECK_FALSE(fs::exists(json));
  const fs::path scene = kCli.path() / "never-scene.json";
  fs::remove(scene);
  const Run rig =
      kCli.run("rig " + (kCli.path() / "missing.bvh").string() + " --out " + scene.string());
  CHECK(rig.exit_code == 2);
  CHECK_FALSE(fs::exists(scene));
}
