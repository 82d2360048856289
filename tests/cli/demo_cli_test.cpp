// `ovoid demo` on damaged assets: its expected results are input like any other (issue 11,
// defect 4) — a corrupt file is an error naming it, exit 2, nothing on stdout.
#include <stdlib.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;

constexpr ovoid::test::CliDir kCli{"demo-cli"};

/// A copy of the shipped pairs, clips and skinned character under `name`, with
/// clips/demo_expected.json replaced.
fs::path assets_with_expected(const std::string& name, const std::string& expected) {
  const fs::path assets = kCli.path() / name;
  fs::remove_all(assets);
  fs::create_directories(assets);
  const fs::path source = fs::path(OVOID_SOURCE_DIR) / "assets";
  fs::copy(source / "pairs", assets / "pairs", fs::copy_options::recursive);
  fs::copy(source / "clips", assets / "clips", fs::copy_options::recursive);
  fs::copy(source / "skinned", assets / "skinned", fs::copy_options::recursive);
  ovoid::test::write_text_file(assets / "clips", "demo_expected.json", expected);
  return assets;
}

/// `ovoid demo` with OVOID_ASSETS set to `assets` (the child inherits this process's environment).
Run run_demo(const fs::path& assets) {
  ::setenv("OVOID_ASSETS", assets.c_str(), 1);
  const Run r = kCli.run("demo --out " + (kCli.path() / "out").string());
  ::unsetenv("OVOID_ASSETS");
  return r;
}

}  // namespace

TEST_CASE("a corrupt expected-results file is an error naming it", "[cli][demo]") {
  // Before, nlohmann::json::parse threw out of the demo: "internal error: [json.exception...]"
  // without the file, after the classifier's words were already on stdout.
  const struct {
    const char* name;
    const char* text;
    const char* message;
  } cases[] = {
      {"truncated", "{\"clips\": {\"demo_clap\": [", ": not valid JSON ("},
      {"garbage",
       "\x7f"
       "ELF\x02\x01",
       ": not valid JSON ("},
      {"no clips", "{\"version\": 1}", ": field 'clips': expected an object of clip names"},
      {"clips not an object", "{\"clips\": [1, 2]}",
       ": field 'clips': expected an object of clip names"},
      {"a clip not an array", "{\"clips\": {\"demo_clap\": 3}}",
       ": field 'clips.demo_clap': expected an array of colliding pairs"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.name);
    const fs::path assets = assets_with_expected(c.name, c.text);
    const Run r = run_demo(assets);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Matchers::Contains((assets / "clips" / "demo_expected.json").string() +
                                                c.message));
    CHECK_THAT(r.err, !Catch::Matchers::Contains("internal error"));
  }
}
