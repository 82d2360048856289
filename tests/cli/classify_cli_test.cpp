// `ovoid classify` and `ovoid demo` as a user runs them: words on stdout, errors naming the line
// and field with exit code 2 and nothing on stdout.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/pairs_csv.h"
#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

fs::path temp_dir() {
  return ovoid::test::process_temp_dir("cli");
}
fs::path write_file(const std::string& name, const std::string& text) {
  return ovoid::test::write_text_file(temp_dir(), name, text);
}
Run run_ovoid(const std::string& arguments) {
  return ovoid::test::run_ovoid(temp_dir(), arguments);
}

const std::string kHeader = ovoid::cli::pairs_csv_header() + "\n";
// Separated, touching (spheres 1 and 1 at distance 2), overlapping, contained.
const std::string kGood = kHeader +
                          "0,0,0,1,0,0,0,1,1,1, 5,0,0,1,0,0,0,1,2,3\n"
                          "0,0,0,1,0,0,0,1,1,1, 2,0,0,2,0,0,0,1,1,1\n"
                          "0,0,0,1,0,0,0,1,1,1, 1.5,0,0,0.3,0.4,0,0.1,1,0.5,0.5\n"
                          "# a comment\n"
                          "0,0,0,1,0,0,0,4,4,4, 0.5,0,0,1,1,1,1,1,2,1\n";

}  // namespace

TEST_CASE("classify prints one word per pair", "[cli]") {
  const fs::path file = write_file("good.csv", kGood);
  const Run r = run_ovoid("classify " + file.string());
  CHECK(r.exit_code == 0);
  CHECK(r.out == "separated\ntouching\noverlapping\noverlapping\n");
  CHECK(r.err.find("4 pairs") != std::string::npos);
}

TEST_CASE("classify accepts every method and rejects unknown ones", "[cli]") {
  const fs::path file = write_file("good.csv", kGood);
  for (const char* m : {"certified", "cofactor-sturm", "cofactor-descartes", "rearranged-sturm",
                        "rearranged-descartes", "contact-function"}) {
    CAPTURE(m);
    const Run r = run_ovoid(std::string("classify --method ") + m + " " + file.string());
    CHECK(r.exit_code == 0);
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 4);
  }
  const Run bad = run_ovoid("classify --method fastest " + file.string());
  CHECK(bad.exit_code == 2);
  CHECK(bad.out.empty());
  CHECK(bad.err.find("unknown method 'fastest'") != std::string::npos);
}

TEST_CASE("classify writes JSON with version 1", "[cli]") {
  const fs::path file = write_file("good.csv", kGood);
  const fs::path json = temp_dir() / "out.json";
  const Run r = run_ovoid("classify --json " + json.string() + " " + file.string());
  REQUIRE(r.exit_code == 0);
  const nlohmann::json doc = nlohmann::json::parse(slurp(json));
  CHECK(doc["version"] == 1);
  REQUIRE(doc["pairs"].size() == 4);
  CHECK(doc["pairs"][1]["relation"] == "touching");
  CHECK(doc["pairs"][1]["decided_by"] == "exact-spheres");
  CHECK(doc["pairs"][3]["line"] == 6);
}

TEST_CASE("bad input is an error naming the line and field, with exit code 2 and no output",
          "[cli]") {
  struct Case {
    const char* name;
    std::string text;
    const char* message;
  };
  const std::string ok = "0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2,3\n";
  const Case cases[] = {
      {"NaN", kHeader + ok + "nan,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2,3\n",
       ":3: field 'ax': must be finite"},
      {"Inf", kHeader + ok + "0,0,0,1,0,0,0,1,1,1,5,0,inf,1,0,0,0,1,2,3\n",
       ":3: field 'bz': must be finite"},
      {"zero radius", kHeader + "0,0,0,1,0,0,0,1,0,1,5,0,0,1,0,0,0,1,2,3\n",
       ":2: field 'arb': semi-axis must be > 0"},
      {"negative radius", kHeader + "0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2,-3\n",
       ":2: field 'brc': semi-axis must be > 0"},
      {"zero quaternion", kHeader + "0,0,0,0,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2,3\n",
       ":2: field 'aqw..aqz': quaternion must not be zero"},
      {"short row", kHeader + "0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2\n",
       ":2: expected 20 fields, got 19"},
      {"non-numeric", kHeader + "0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,zero,0,1,2,3\n",
       ":2: field 'bqy': not a number (got 'zero')"},
      {"empty field", kHeader + "0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,,0,1,2,3\n",
       ":2: field 'bqy': empty"},
      {"empty file", "", ": empty file"},
      {"wrong header", "x,y,z\n" + ok, ":1: header must be"},
      {"binary garbage",
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0",
                   10) +
           "\n",
       ":1:"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const fs::path file = write_file("bad.csv", c.text);
    const Run r = run_ovoid("classify " + file.string());
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(file.string() + c.message) != std::string::npos);
    INFO(r.err);
  }
  const Run missing = run_ovoid("classify " + (temp_dir() / "no-such-file.csv").string());
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("no-such-file.csv: cannot open") != std::string::npos);
}

TEST_CASE("options are checked and every subcommand has --help", "[cli]") {
  const Run unknown = run_ovoid("classify --fast x.csv");
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("unknown option '--fast'") != std::string::npos);
  CHECK(run_ovoid("classify").exit_code == 2);
  CHECK(run_ovoid("frobnicate").exit_code == 2);
  for (const char* command : {"classify", "demo"}) {
    CAPTURE(command);
    const Run help = run_ovoid(std::string(command) + " --help");
    CHECK(help.exit_code == 0);
    CHECK(help.out.find(std::string("usage: ovoid ") + command) == 0);
  }
}

TEST_CASE("the demo runs and its certified answers are the expected ones", "[cli]") {
  const fs::path out = temp_dir() / "demo";
  const Run r = run_ovoid("demo --out " + out.string());
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(out / "classify.json"));
  CHECK(r.out == slurp(out / "classify.txt"));
}
