// Every finite double is a number ovoid reads, subnormals included (issue 11, defect 1): the
// pair CSV of `ovoid classify` and the numeric options, on the real binary.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "io/pairs_csv.h"
#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;

constexpr ovoid::test::CliDir kCli{"numbers-cli"};

}  // namespace

TEST_CASE("classify reads every finite double, subnormals included", "[cli][number]") {
  // 5e-324 is 2^-1074, the smallest subnormal; strtod reports ERANGE on it, and classify called
  // that "out of range". Each answer below holds in closed form, exactly:
  const std::string rows[][2] = {
      // unit spheres at distance 2 - 2^-1074 < 2 overlap, at 2 + 2^-1074 they are apart
      {"5e-324,0,0,1,0,0,0,1,1,1,2,0,0,1,0,0,0,1,1,1", "overlapping"},
      {"-5e-324,0,0,1,0,0,0,1,1,1,2,0,0,1,0,0,0,1,1,1", "separated"},
      // a sphere of radius 2^-1074 far from the unit sphere, and straddling its surface
      {"0,0,0,1,0,0,0,5e-324,5e-324,5e-324,2,0,0,1,0,0,0,1,1,1", "separated"},
      {"0,0,0,1,0,0,0,5e-324,5e-324,5e-324,1,0,0,1,0,0,0,1,1,1", "overlapping"},
      // a disk 2^-1074 thick at x = 1 + 2^-52 misses the unit sphere (which reaches x = 1)
      {"0,0,0,1,0,0,0,1,1,1,1.0000000000000002,0,0,1,0,0,0,5e-324,1,1", "separated"},
      // a disk 2^-1074 thick through the unit sphere's centre
      {"0,0,0,1,0,0,0,5e-324,1,1,0.5,0,0,1,0,0,0,1,1,1", "overlapping"},
      // hexadecimal, as format_pair_row's readers may write it
      {"0x1p-1074,0,0,1,0,0,0,1,1,1,2,0,0,1,0,0,0,1,1,1", "overlapping"},
  };
  std::string text = ovoid::cli::pairs_csv_header() + "\n", expected;
  for (const auto& row : rows) {
    text += row[0] + "\n";
    expected += row[1] + "\n";
  }
  const fs::path file = kCli.write("subnormal.csv", text);
  const Run r = kCli.run("classify " + file.string());
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out == expected);
}

TEST_CASE("classify calls out of range only what is beyond the largest double", "[cli][number]") {
  const fs::path file = ovoid::test::write_text_file(
      kCli.path(), "huge.csv",
      ovoid::cli::pairs_csv_header() + "\n1e400,0,0,1,0,0,0,1,1,1,2,0,0,1,0,0,0,1,1,1\n");
  const Run r = kCli.run("classify " + file.string());
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Matchers::Contains(file.string() +
                                              ":2: field 'ax': out of range, beyond the largest "
                                              "double 1.7976931348623157e308 (got '1e400')"));
}

TEST_CASE("numeric options read subnormals as numbers", "[cli][number]") {
  // --clearance 5e-324 was "expected a number": std::stod throws out_of_range on underflow.
  const std::string clip = std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_walk.bvh";
  const Run r = kCli.run("check " + clip + " --clearance 5e-324");
  INFO(r.err);
  CHECK(r.exit_code != 2);
  CHECK_THAT(r.err, !Catch::Matchers::Contains("expected a number"));
}
