// `ovoid classify` and `ovoid demo` as a user runs them: words on stdout, errors naming the line
// and field with exit code 2 and nothing on stdout.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/classify.h"
#include "io/pairs_csv.h"
#include "testkit/pairsets.h"
#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"cli"};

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
  const fs::path file = kCli.write("good.csv", kGood);
  const Run r = kCli.run("classify " + file.string());
  CHECK(r.exit_code == 0);
  CHECK(r.out == "separated\ntouching\noverlapping\noverlapping\n");
  CHECK(r.err.find("4 pairs") != std::string::npos);
}

TEST_CASE("classify accepts every method and rejects unknown ones", "[cli]") {
  const fs::path file = kCli.write("good.csv", kGood);
  for (const char* m : {"certified", "cofactor-sturm", "cofactor-descartes", "rearranged-sturm",
                        "rearranged-descartes", "contact-function"}) {
    CAPTURE(m);
    const Run r = kCli.run(std::string("classify --method ") + m + " " + file.string());
    CHECK(r.exit_code == 0);
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 4);
  }
  const Run bad = kCli.run("classify --method fastest " + file.string());
  CHECK(bad.exit_code == 2);
  CHECK(bad.out.empty());
  CHECK(bad.err.find("unknown method 'fastest'") != std::string::npos);
}

TEST_CASE("classify writes JSON with version 1", "[cli]") {
  const fs::path file = kCli.write("good.csv", kGood);
  const fs::path json = kCli.path() / "out.json";
  const Run r = kCli.run("classify --json " + json.string() + " " + file.string());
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
    const fs::path file = kCli.write("bad.csv", c.text);
    const Run r = kCli.run("classify " + file.string());
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(file.string() + c.message) != std::string::npos);
    INFO(r.err);
  }
  const Run missing = kCli.run("classify " + (kCli.path() / "no-such-file.csv").string());
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("no-such-file.csv: cannot open") != std::string::npos);
}

TEST_CASE("options are checked and every subcommand has --help", "[cli]") {
  const Run unknown = kCli.run("classify --fast x.csv");
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("unknown option '--fast'") != std::string::npos);
  CHECK(kCli.run("classify").exit_code == 2);
  CHECK(kCli.run("frobnicate").exit_code == 2);
  for (const char* command : {"classify", "demo"}) {
    CAPTURE(command);
    const Run help = kCli.run(std::string(command) + " --help");
    CHECK(help.exit_code == 0);
    CHECK(help.out.find(std::string("usage: ovoid ") + command) == 0);
  }
}

TEST_CASE("the demo runs and its certified answers are the expected ones", "[cli]") {
  const fs::path out = kCli.path() / "demo";
  const Run r = kCli.run("demo --out " + out.string());
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(out / "classify.json"));
  CHECK(r.out == slurp(out / "classify.txt"));
}

namespace {

/// Row i of the mixed file in one of five spellings, all of the same doubles: as format_pair_row
/// writes it (%.17g, the reader's one-pass path), spaces around the fields, a CR line end,
/// hexadecimal floating point and explicit '+' signs (these three go through strtod).
std::string spelled_row(const ovoid::Ellipsoid& a, const ovoid::Ellipsoid& b, size_t i) {
  const std::string plain = ovoid::cli::format_pair_row(a, b);
  switch (i % 5) {
    case 1: {
      std::string spaced;
      for (char c : plain) spaced += c == ',' ? std::string(" ,\t ") : std::string(1, c);
      return " " + spaced + " ";
    }
    case 2:
      return plain + "\r";
    case 3:
    case 4: {
      std::string out;
      for (const ovoid::Ellipsoid* e : {&a, &b}) {
        const double v[10] = {e->center()(0),       e->center()(1),       e->center()(2),
                              e->orientation().w(), e->orientation().x(), e->orientation().y(),
                              e->orientation().z(), e->radii()(0),        e->radii()(1),
                              e->radii()(2)};
        for (double x : v) {
          char text[64];
          std::snprintf(text, sizeof text, i % 5 == 3 ? "%a" : "%+.17g", x);
          out += (out.empty() ? "" : ",") + std::string(text);
        }
      }
      return out;
    }
    default:
      return plain;
  }
}

}  // namespace

TEST_CASE("classify answers the scalar classify's words row by row on a mixed file", "[cli]") {
  // Separated and overlapping (generic), near-tangent on both sides, exactly touching and
  // contained pairs, interleaved, each row spelled one of five ways: the command (its one-pass
  // reader, its blocks through classify_batch) prints, row by row, what the scalar classify of
  // the same doubles answers, and its JSON names the same deciding level.
  const std::uint32_t seed = 15003;
  CAPTURE(seed);
  std::vector<ovoid::testkit::LabelledPair> pairs;
  for (const ovoid::testkit::PairSet& set :
       {ovoid::testkit::generic_set(seed, 300, 300), ovoid::testkit::near_tangent_set(seed, 8),
        ovoid::testkit::touching_set(seed, 120), ovoid::testkit::containment_set(seed, 60)}) {
    pairs.insert(pairs.end(), set.pairs.begin(), set.pairs.end());
  }
  // Interleave the sets so that every block mixes them.
  std::vector<ovoid::testkit::LabelledPair> mixed;
  for (size_t stride = 7, k = 0; k < stride; ++k) {
    for (size_t i = k; i < pairs.size(); i += stride) mixed.push_back(pairs[i]);
  }
  std::string text = kHeader;
  std::string expected;
  std::vector<ovoid::ClassifyResult> scalar;
  int counts[3] = {};
  for (size_t i = 0; i < mixed.size(); ++i) {
    text += spelled_row(mixed[i].a, mixed[i].b, i) + "\n";
    scalar.push_back(ovoid::classify(mixed[i].a, mixed[i].b));
    expected += std::string(ovoid::to_string(scalar.back().relation)) + "\n";
    ++counts[static_cast<int>(scalar.back().relation)];
  }
  // The file is representative: every relation is there in numbers.
  CHECK(counts[0] > 300);
  CHECK(counts[1] > 50);
  CHECK(counts[2] > 300);
  const fs::path file = kCli.write("mixed.csv", text);
  const fs::path json = kCli.path() / "mixed.json";
  const Run r = kCli.run("classify --json " + json.string() + " " + file.string());
  REQUIRE(r.exit_code == 0);
  CHECK(r.out == expected);
  const nlohmann::json doc = nlohmann::json::parse(slurp(json));
  REQUIRE(doc["pairs"].size() == mixed.size());
  int differ = 0;
  for (size_t i = 0; i < mixed.size(); ++i) {
    const nlohmann::json& row = doc["pairs"][i];
    differ += row["line"] != static_cast<int>(i) + 2 ||
              row["relation"] != ovoid::to_string(scalar[i].relation) ||
              row["decided_by"] != ovoid::to_string(scalar[i].decided_by);
  }
  CHECK(differ == 0);

  SECTION("a bad row deep in the file is still an error naming its line and field") {
    // The reader's one-pass path hands every row it does not take to the general one, which
    // words the errors as before: the same messages, with nothing printed.
    const struct {
      const char* row;
      const char* message;
    } bad[] = {
        {"0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2x,3", "field 'brb': not a number (got '2x')"},
        {"0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2,1e999",
         "field 'brc': out of range, beyond the largest double"},
        {"0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2,-3", "field 'brc': semi-axis must be > 0"},
        {"0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2,3,4", "expected 20 fields, got 21"},
        {"0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2", "expected 20 fields, got 19"},
        {"0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,2,3 4", "field 'brc': not a number (got '3 4')"},
        {"0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,nan,2,3", "field 'bra': must be finite"},
        {"0,0,0,1,0,0,0,1,1,1,5,0,0,1,0,0,0,1,,3", "field 'brb': empty"},
    };
    const size_t line = mixed.size() + 2;
    for (const auto& b : bad) {
      CAPTURE(b.row);
      const fs::path bad_file =
          kCli.write("mixed-bad.csv", text + b.row + "\n" + text.substr(kHeader.size()));
      const Run e = kCli.run("classify " + bad_file.string());
      CHECK(e.exit_code == 2);
      CHECK(e.out.empty());
      CHECK(e.err.find(bad_file.string() + ":" + std::to_string(line) + ": " + b.message) !=
            std::string::npos);
      INFO(e.err);
    }
  }
}
