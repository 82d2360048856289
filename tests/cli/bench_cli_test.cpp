// `ovoid bench` as a user runs it, on a tiny study (--pairs) so that it takes seconds: the files it
// writes, the JSON schema, error counts consistent with the exact oracle's labels, and exit code 2
// with nothing on stdout for bad options.
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"bench-cli"};

bool have_gnuplot() {
  return std::system("gnuplot --version > /dev/null 2>&1") == 0;
}

const std::set<std::string> kMethods = {"cofactor-sturm",    "cofactor-descartes",
                                        "rearranged-sturm",  "rearranged-descartes",
                                        "classify",          "contact-function",
                                        "fcl-libccd",        "fcl-indep",
                                        "gjk-polyhedra-6",   "gjk-polyhedra-50",
                                        "gjk-polyhedra-170", "enclosing-spheres",
                                        "core-spheres",      "aabb"};
const std::set<std::string> kSets = {
    "generic-separated", "generic-colliding", "generic", "near-tangent",
    "touching",          "extreme",           "stress",  "all"};

}  // namespace

TEST_CASE("bench writes results, summary, plots and JSON whose counts agree with the oracle",
          "[cli][bench]") {
  const fs::path out = kCli.path() / "study";
  fs::remove_all(out);
  const fs::path json = out / "results.json";
  // The body study without the shared characters (each skipped with a line), so that the run
  // takes seconds whether ../shared/data is there or not (the child inherits the environment).
  ::setenv("OVOID_SHARED_DATA", (kCli.path() / "no-shared-data").c_str(), 1);
  const Run r = kCli.run("bench --quick --pairs 28 --repetitions 3 --out " + out.string() +
                         " --json " + json.string());
  ::unsetenv("OVOID_SHARED_DATA");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::exists(out / "results.csv"));
  CHECK(fs::exists(out / "summary.md"));
  CHECK(r.out == slurp(out / "summary.md"));
  if (have_gnuplot()) {
    CHECK(fs::file_size(out / "runtime_vs_error.png") > 1000);
    CHECK(fs::file_size(out / "error_vs_epsilon.png") > 1000);
  }

  const nlohmann::json doc = nlohmann::json::parse(slurp(json));
  CHECK(doc["version"] == 1);
  CHECK(doc["machine"]["cpu"].is_string());
  CHECK(doc["machine"]["compiler"].is_string());
  const nlohmann::json& results = doc["results"];
  REQUIRE(results.size() == kMethods.size() * kSets.size());

  // Pairs per set, from the classify rows; the oracle's collide/separate split of each set, from
  // two methods with one-sided errors only: enclosing spheres never miss a collision and core
  // spheres never invent one.
  std::map<std::string, int> pairs;
  for (const nlohmann::json& row : results) {
    for (const char* key : {"method", "set", "pairs", "ns_per_pair_median", "ns_per_pair_min",
                            "ns_per_pair_max", "false_collide", "false_separate", "errors"}) {
      CAPTURE(key);
      REQUIRE(row.contains(key));
    }
    const std::string method = row["method"], set = row["set"];
    CAPTURE(method, set);
    CHECK(kMethods.count(method) == 1);
    CHECK(kSets.count(set) == 1);
    const int n = row["pairs"], fc = row["false_collide"], fs_ = row["false_separate"];
    CHECK(n > 0);
    CHECK(fc >= 0);
    CHECK(fs_ >= 0);
    CHECK(row["errors"] == fc + fs_);
    CHECK(fc + fs_ <= n);
    const double lo = row["ns_per_pair_min"], mid = row["ns_per_pair_median"],
                 hi = row["ns_per_pair_max"];
    CHECK(lo > 0);
    CHECK(lo <= mid);
    CHECK(mid <= hi);
    if (pairs.count(set)) CHECK(pairs[set] == n);
    pairs[set] = n;
    if (method == "classify") {
      CHECK(row["errors"] == 0);
      CHECK(row["relation_errors"] == 0);
      int decided = 0;
      for (const auto& level : row["decided_by"].items()) decided += level.value().get<int>();
      CHECK(decided == n);
    }
    if (method == "enclosing-spheres") CHECK(fs_ == 0);
    if (method == "core-spheres") CHECK(fc == 0);
    // Inscribed polyhedra can only miss collisions. Not on the extreme set: libccd's GJK uses
    // absolute tolerances, and on the pairs scaled to 1e-6 file units it reports an intersection
    // after one iteration for separated pairs (seen with seed 52004), a peer failure the study
    // shows (the stress set's 1e-8 ellipsoids likewise).
    if (method.rfind("gjk-polyhedra-", 0) == 0 && set != "extreme" && set != "stress" &&
        set != "all")
      CHECK(fc == 0);
  }
  CHECK(pairs["generic"] == pairs["generic-separated"] + pairs["generic-colliding"]);
  // The stress set is timed on its own, not in "all"; pairs FCL cannot finish are left out of it
  // and listed.
  CHECK(pairs["all"] ==
        pairs["generic"] + pairs["near-tangent"] + pairs["touching"] + pairs["extreme"]);
  REQUIRE(doc["excluded"].is_array());
  CHECK(pairs["stress"] + static_cast<int>(doc["excluded"].size()) == 28);

  // The near-tangent breakdown adds up to the near-tangent rows.
  std::map<std::string, int> near_errors, near_pairs;
  for (const nlohmann::json& e : doc["near_tangent"]) {
    near_errors[e["method"]] += e["errors"].get<int>();
    near_pairs[e["method"]] += e["pairs"].get<int>();
  }
  for (const nlohmann::json& row : results) {
    if (row["set"] != "near-tangent") continue;
    CAPTURE(row["method"]);
    CHECK(near_errors[row["method"]] == row["errors"]);
    CHECK(near_pairs[row["method"]] == row["pairs"]);
  }

  // The body study (bench/body_study.h): the shipped skinned character always, its skin answer
  // the closed form's 13 pair-frames (assets/skinned/demo_reach_expected.json); every row's
  // counts and times consistent; the absent shared characters skipped, each with a line.
  REQUIRE(doc["body"]["rows"].is_array());
  REQUIRE(doc["body"]["rows"].size() == 1);
  REQUIRE(doc["body"]["skipped"].size() == 3);
  for (const char* name : {"cesium_man.glb", "robot_expressive.glb", "bcn_epileptic.x"})
    CHECK_THAT(r.out,
               Catch::Matchers::Contains(std::string("Skipped: ") + name + ": not found in"));
  const nlohmann::json& reach = doc["body"]["rows"][0];
  CHECK(reach["character"] == "demo_reach.glb");
  CHECK(reach["frames"] == 61);
  CHECK(reach["pair_frames_on_skin"] == 13);
  CHECK(reach["recall"] == 1.0);  // the fitted ellipsoids see its one crossing
  for (const nlohmann::json& row : doc["body"]["rows"]) {
    CAPTURE(row.dump());
    const long flagged = row["pair_frames_flagged"], on_skin = row["pair_frames_on_skin"],
               both = row["pair_frames_both"];
    CHECK(both <= flagged);
    CHECK(both <= on_skin);
    if (flagged > 0) CHECK(row["precision"].get<double>() == double(both) / flagged);
    if (on_skin > 0) CHECK(row["recall"].get<double>() == double(both) / on_skin);
    for (const char* m : {"ellipsoids", "skin"}) {
      const std::string k = std::string(m) + "_ms_per_frame_";
      CHECK(row[k + "min"].get<double>() > 0);
      CHECK(row[k + "min"].get<double>() <= row[k + "median"].get<double>());
      CHECK(row[k + "median"].get<double>() <= row[k + "max"].get<double>());
    }
  }
  CHECK_THAT(r.out, Catch::Matchers::Contains("| demo_reach.glb | reach | 61 |"));

  // results.csv holds the same rows after its header comments.
  std::istringstream csv(slurp(out / "results.csv"));
  std::string line;
  int rows = 0;
  bool named_machine = false;
  while (std::getline(csv, line)) {
    if (line.rfind("# machine: ", 0) == 0) named_machine = true;
    if (!line.empty() && line[0] != '#' && line.rfind("method,", 0) != 0) ++rows;
  }
  CHECK(named_machine);
  CHECK(rows == static_cast<int>(results.size()));
}

TEST_CASE("bench rejects bad options with exit code 2 and nothing on stdout", "[cli][bench]") {
  for (const char* args : {"bench", "bench --quick", "bench --out", "bench --out x --pairs 0",
                           "bench --out x --pairs ten", "bench --out x --repetitions -1",
                           "bench --out x --fast", "bench --out x extra"}) {
    CAPTURE(args);
    const Run r = kCli.run(args);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("ovoid bench: ") == 0);
  }
  const Run help = kCli.run("bench --help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("usage: ovoid bench") == 0);
}
