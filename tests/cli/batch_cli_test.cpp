// `ovoid check PATH...` over many files (issue 15): each file's report and text are those of its
// one-file run, in input order (a folder's files sorted in its place), the same bytes for every
// --jobs N; a file that cannot be read is an error line while the others are still checked, and
// the run exits 2 at the end.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"batch-cli"};

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

const fs::path kClips = fs::path(OVOID_SOURCE_DIR) / "assets" / "clips";

/// The report without its run time ("stats.seconds", the one value that varies by run).
nlohmann::json without_seconds(nlohmann::json report) {
  report["stats"].erase("seconds");
  return report;
}

/// JSON lines text without the run times: the stats' "seconds": NUMBER (pairs' "seconds" are
/// arrays and stay).
std::string lines_without_seconds(const std::string& text) {
  return std::regex_replace(text, std::regex("\"seconds\":[-+0-9.eE]+"), "\"seconds\":T");
}

/// The stats lines of stderr ("... frames in T s ...") and the closing summary vary by run.
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Two shipped clips, a file that is no BVH, and a folder holding a copy of one clip and, in a
/// subfolder, another clip and a file check does not read.
struct Library {
  fs::path clap = kClips / "demo_clap.bvh", walk = kClips / "demo_walk.bvh", bad, folder;
  std::vector<fs::path> expanded;  ///< the files in the order the run must report them
  Library() {
    const fs::path dir = kCli.path() / "library";
    fs::remove_all(dir);
    fs::create_directories(dir / "folder" / "sub");
    bad = ovoid::test::write_text_file(dir, "bad.bvh", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 x 0\n");
    folder = dir / "folder";
    fs::copy_file(kClips / "demo_arm_swing.bvh", folder / "sub" / "b_swing.bvh");
    fs::copy_file(kClips / "demo_clap.bvh", folder / "a_clap.BVH");
    ovoid::test::write_text_file(folder, "notes.txt", "not a clip\n");
    expanded = {clap, bad, walk, folder / "a_clap.BVH", folder / "sub" / "b_swing.bvh"};
  }
  std::string arguments() const {
    return quoted(clap) + " " + quoted(bad) + " " + quoted(walk) + " " + quoted(folder);
  }
};

}  // namespace

TEST_CASE("check of several files: each JSON line is the file's one-file report, in input order",
          "[cli][check][batch]") {
  const Library lib;
  const fs::path lines_path = kCli.path() / "lines.jsonl";
  const Run batch =
      kCli.run("check " + lib.arguments() + " --jobs 2 --json-lines " + quoted(lines_path));
  INFO(batch.err);
  CHECK(batch.exit_code == 2);  // the bad file, reported at the end; the others still ran
  const std::vector<std::string> lines = split_lines(slurp(lines_path));
  REQUIRE(lines.size() == lib.expanded.size());
  std::string expected_text;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const fs::path& file = lib.expanded[i];
    CAPTURE(file);
    const nlohmann::json line = nlohmann::json::parse(lines[i]);
    CHECK(lines[i] == line.dump());  // compact, one line
    CHECK(line["file"] == file.string());
    const fs::path one_json = kCli.path() / "one.json";
    fs::remove(one_json);
    const Run one = kCli.run("check " + quoted(file) + " --json " + quoted(one_json));
    if (file == lib.bad) {
      REQUIRE(one.exit_code == 2);
      const std::string prefix = "ovoid check: error: ";
      REQUIRE(one.err.rfind(prefix, 0) == 0);
      const std::string message = one.err.substr(prefix.size(), one.err.size() - prefix.size() - 1);
      CHECK(message.find(file.string()) == 0);  // names the file
      CHECK(line == nlohmann::json({{"file", file.string()}, {"error", message}}));
      CHECK(batch.err.find(one.err) != std::string::npos);
      continue;
    }
    REQUIRE(one.exit_code <= 1);
    CHECK(without_seconds(line) == without_seconds(nlohmann::json::parse(slurp(one_json))));
    expected_text += one.out;
  }
  // The text on stdout is the one-file runs' text, file after file.
  CHECK(batch.out == expected_text);
}

TEST_CASE("check of several files gives the same bytes for every --jobs N", "[cli][check][batch]") {
  const Library lib;
  const fs::path one = kCli.path() / "jobs1.jsonl", two = kCli.path() / "jobs2.jsonl";
  const Run a = kCli.run("check " + lib.arguments() + " --jobs 1 --json-lines " + quoted(one));
  const Run b = kCli.run("check " + lib.arguments() + " --jobs 2 --json-lines " + quoted(two));
  CHECK(a.exit_code == 2);
  CHECK(b.exit_code == 2);
  CHECK(a.out == b.out);
  CHECK(!a.out.empty());
  CHECK(lines_without_seconds(slurp(one)) == lines_without_seconds(slurp(two)));
  // stderr: the same lines in the same order, up to the run times.
  const std::regex times("[0-9.e+-]+ s|[0-9.]+ ms a file|[0-9] jobs?");
  CHECK(std::regex_replace(a.err, times, "T") == std::regex_replace(b.err, times, "T"));
}

TEST_CASE("check of several files exits 1 on a collision in any file, 0 when none",
          "[cli][check][batch]") {
  const fs::path walk = kClips / "demo_walk.bvh", clap = kClips / "demo_clap.bvh";
  REQUIRE(kCli.run("check " + quoted(walk)).exit_code == 0);
  REQUIRE(kCli.run("check " + quoted(clap)).exit_code == 1);
  CHECK(kCli.run("check " + quoted(walk) + " " + quoted(walk)).exit_code == 0);
  CHECK(kCli.run("check " + quoted(walk) + " " + quoted(clap) + " --jobs 2").exit_code == 1);
  // --json-lines - puts the lines on stdout and the text on stderr; the same file twice is two
  // lines.
  const Run to_stdout = kCli.run("check " + quoted(walk) + " " + quoted(walk) + " --json-lines -");
  CHECK(to_stdout.exit_code == 0);
  CHECK(split_lines(to_stdout.out).size() == 2);
  CHECK(to_stdout.err.find("frames 0:") != std::string::npos);
}

TEST_CASE("check refuses the one-file options with several files, before any output",
          "[cli][check][batch]") {
  const fs::path walk = kClips / "demo_walk.bvh";
  const std::string two = "check " + quoted(walk) + " " + quoted(walk);
  for (const std::string& option :
       {std::string("--json out.json"), std::string("--dump-joints j.csv"),
        std::string("--dump-ellipsoids e.csv"), std::string("--html page"),
        std::string("--baseline old.json"), std::string("--junit j.xml")}) {
    CAPTURE(option);
    const Run r = kCli.run(two + " " + option);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("option '" + option.substr(0, option.find(' ')) + "': only for one file") !=
          std::string::npos);
  }
  const Run json = kCli.run("check " + quoted(kClips) + " --json out.json");
  CHECK(json.exit_code == 2);
  CHECK(json.err.find("use --json-lines PATH") != std::string::npos);
  const Run jobs = kCli.run(two + " --jobs 0");
  CHECK(jobs.exit_code == 2);
  CHECK(jobs.err.find("option '--jobs'") != std::string::npos);
  const fs::path empty = kCli.path() / "empty";
  fs::create_directories(empty);
  const Run none = kCli.run("check " + quoted(empty));
  CHECK(none.exit_code == 2);
  CHECK(none.err.find(empty.string() + ": the folder holds no file") != std::string::npos);
}
