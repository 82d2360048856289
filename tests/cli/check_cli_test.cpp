// `ovoid check` and `ovoid rig` as a user runs them: exit codes 0 / 1 / 2, the JSON report's
// schema, errors that name the file or key with nothing on stdout.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/cli_run.h"
#include "tests/support/shared_data.h"
#include "tests/support/swing_clip.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"check-cli"};

}  // namespace

TEST_CASE("check exits 1 on interpenetration and writes the JSON report", "[cli][check]") {
  const fs::path clip = kCli.write("swing.bvh", ovoid::test::swing_clip(true));
  const fs::path json_path = kCli.path() / "report.json";
  const Run r = kCli.run("check '" + clip.string() + "' --json '" + json_path.string() + "'");
  CAPTURE(r.out, r.err);
  REQUIRE(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Matchers::Contains("colliding pairs"));
  const nlohmann::json doc = nlohmann::json::parse(slurp(json_path));
  CHECK(doc["version"] == 1);
  CHECK(doc["frames"] == 5);
  CHECK(doc["fps"].get<double>() == Approx(10.0));
  REQUIRE(doc["collisions"].is_array());
  REQUIRE(!doc["collisions"].empty());
  for (const nlohmann::json& c : doc["collisions"]) {
    CHECK(c["a"].get<std::string>() < c["b"].get<std::string>());
    for (const char* key :
         {"intervals", "deepest_frame", "min_scale", "max_depth", "contact_point", "seconds"}) {
      CHECK(c.contains(key));
    }
    CHECK(c["min_scale"].get<double>() <= 1.0);
    for (const nlohmann::json& interval : c["intervals"]) CHECK(interval[0] <= interval[1]);
  }
  // Sorted pairs, deterministic.
  for (size_t i = 1; i < doc["collisions"].size(); ++i) {
    const auto& p = doc["collisions"][i - 1];
    const auto& q = doc["collisions"][i];
    CHECK(std::make_pair(p["a"].get<std::string>(), p["b"].get<std::string>()) <
          std::make_pair(q["a"].get<std::string>(), q["b"].get<std::string>()));
  }
  CHECK(doc["skipped"].is_array());
  CHECK(doc["warnings"].is_array());
  const Run again = kCli.run("check '" + clip.string() + "' --json -");
  nlohmann::json first = doc, second = nlohmann::json::parse(again.out);
  first.erase("stats");
  second.erase("stats");
  CHECK(first == second);
}

TEST_CASE("check exits 0 on a clean clip, and honours --frames and --fps", "[cli][check]") {
  const fs::path clip = kCli.write("calm.bvh", ovoid::test::swing_clip(false));
  const Run r = kCli.run("check '" + clip.string() + "'");
  CAPTURE(r.out, r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("no interpenetration"));
  const Run sub = kCli.run("check '" + clip.string() + "' --frames 1:2 --json -");
  REQUIRE(sub.exit_code == 0);
  CHECK(nlohmann::json::parse(sub.out)["frames"] == 2);
  const Run fast = kCli.run("check '" + clip.string() + "' --fps 40 --json -");
  REQUIRE(fast.exit_code == 0);
  CHECK(nlohmann::json::parse(fast.out)["frames"] == 17);  // 0.4 s at 40 fps, both ends
}

TEST_CASE("check dumps joints and ellipsoids as CSV", "[cli][check]") {
  const fs::path clip = kCli.write("calm.bvh", ovoid::test::swing_clip(false));
  const fs::path joints = kCli.path() / "joints.csv", ellipsoids = kCli.path() / "ellipsoids.csv";
  const Run r = kCli.run("check '" + clip.string() + "' --frames 0:1 --dump-joints '" +
                         joints.string() + "' --dump-ellipsoids '" + ellipsoids.string() + "'");
  REQUIRE(r.exit_code == 0);
  const std::string j = slurp(joints), e = slurp(ellipsoids);
  CHECK(j.rfind("frame,joint,x,y,z\n", 0) == 0);
  CHECK_THAT(j, Catch::Matchers::Contains("\n0,Hips,0,0,0\n0,Spine,0,10,0\n"));
  CHECK_THAT(j, Catch::Matchers::Contains("\n1,Head,"));
  CHECK(e.rfind("frame,name,cx,cy,cz,qw,qx,qy,qz,ra,rb,rc\n", 0) == 0);
  CHECK_THAT(e, Catch::Matchers::Contains("\n0,LeftArm,"));
}

TEST_CASE("check reports bad input with exit code 2 and nothing on stdout", "[cli][check]") {
  const Run missing = kCli.run("check /nonexistent/clip.bvh");
  CHECK(missing.exit_code == 2);
  CHECK(missing.out.empty());
  CHECK_THAT(missing.err, Catch::Matchers::Contains("/nonexistent/clip.bvh"));

  const fs::path garbage = kCli.write("garbage.bvh", "HIERARCHY\nROOT {{{ nonsense\n");
  const Run bad = kCli.run("check '" + garbage.string() + "'");
  CHECK(bad.exit_code == 2);
  CHECK(bad.out.empty());

  kCli.write("calm.bvh", ovoid::test::swing_clip(false));
  const fs::path unknown =
      kCli.write("unknown.json",
                 "{\"version\": 1, \"characters\": [{\"clip\": \"calm.bvh\", \"colour\": 1}]}");
  const Run key = kCli.run("check '" + unknown.string() + "'");
  CHECK(key.exit_code == 2);
  CHECK(key.out.empty());
  CHECK_THAT(key.err, Catch::Matchers::Contains("characters[0].colour"));

  const fs::path bone =
      kCli.write("bone.json",
                 "{\"version\": 1, \"characters\": [{\"clip\": \"calm.bvh\", \"ellipsoids\": "
                 "{\"LeftFoot\": {\"radii\": [1, 1, 1]}}}]}");
  const Run missing_bone = kCli.run("check '" + bone.string() + "'");
  CHECK(missing_bone.exit_code == 2);
  CHECK_THAT(missing_bone.err, Catch::Matchers::Contains("LeftFoot"));

  const fs::path clip = kCli.path() / "calm.bvh";
  CHECK(kCli.run("check '" + clip.string() + "' --frames 3:99").exit_code == 2);
  CHECK(kCli.run("check '" + clip.string() + "' --frames x").exit_code == 2);
  CHECK(kCli.run("check '" + clip.string() + "' --fps -3").exit_code == 2);
  CHECK(kCli.run("check '" + clip.string() + "' --bogus").exit_code == 2);
  CHECK(kCli.run("check").exit_code == 2);
}

TEST_CASE("rig writes an editable scene that checks like the clip", "[cli][rig]") {
  const fs::path clip = kCli.write("swing.bvh", ovoid::test::swing_clip(true));
  const fs::path scene = kCli.path() / "rigs" / "swing_rig.json";
  const Run r = kCli.run("rig '" + clip.string() + "' --out '" + scene.string() + "'");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json doc = nlohmann::json::parse(slurp(scene));
  CHECK(doc["version"] == 1);
  CHECK(doc["characters"][0]["generate_rig"] == false);
  CHECK(doc["characters"][0]["clip"] == "../swing.bvh");
  CHECK(doc["characters"][0]["ellipsoids"].contains("LeftArm"));
  const Run from_clip = kCli.run("check '" + clip.string() + "' --json -");
  const Run from_scene = kCli.run("check '" + scene.string() + "' --json -");
  REQUIRE(from_scene.exit_code == from_clip.exit_code);
  CHECK(nlohmann::json::parse(from_clip.out)["collisions"] ==
        nlohmann::json::parse(from_scene.out)["collisions"]);
  CHECK(kCli.run("rig '" + clip.string() + "'").exit_code == 2);  // --out is required
}

TEST_CASE("check --clearance lists near misses without changing the exit code", "[cli][check]") {
  const fs::path clip = kCli.write("calm.bvh", ovoid::test::swing_clip(false));
  const Run plain = kCli.run("check '" + clip.string() + "' --json -");
  REQUIRE(plain.exit_code == 0);
  CHECK_FALSE(nlohmann::json::parse(plain.out).contains("near_misses"));
  // The arms (25 cm from the spine, 50 cm long) pass close to the head and torso: a clearance of
  // 30 cm catches some pairs, a clearance of 0.001 cm none of those that 30 cm does not.
  const Run wide = kCli.run("check '" + clip.string() + "' --clearance 30 --json -");
  CAPTURE(wide.out, wide.err);
  REQUIRE(wide.exit_code == 0);
  const nlohmann::json doc = nlohmann::json::parse(wide.out);
  CHECK(doc["clearance"] == 30);
  REQUIRE(!doc["near_misses"].empty());
  for (const nlohmann::json& m : doc["near_misses"]) {
    CHECK(m["a"].get<std::string>() < m["b"].get<std::string>());
    CHECK(m["min_scale"].get<double>() > 1.0);  // separated
  }
  const Run narrow = kCli.run("check '" + clip.string() + "' --clearance 0.001 --json -");
  CHECK(nlohmann::json::parse(narrow.out)["near_misses"].size() <= doc["near_misses"].size());
  CHECK(kCli.run("check '" + clip.string() + "' --clearance 0").exit_code == 2);
}

TEST_CASE("check --list names a file's animations and --animation picks one by name or index",
          "[cli][check][animation]") {
  const fs::path clip = kCli.write("one.bvh", ovoid::test::swing_clip(true));
  const Run list = kCli.run("check '" + clip.string() + "' --list");
  CHECK(list.exit_code == 0);
  CHECK_THAT(list.out, Catch::Matchers::Contains("1 animation\n"));
  CHECK_THAT(list.out, Catch::Matchers::Contains("0.400 s  5 keys"));
  const Run by_index = kCli.run("check '" + clip.string() + "' --animation 0");
  CHECK(by_index.exit_code == 1);
  const Run missing = kCli.run("check '" + clip.string() + "' --animation 1");
  CHECK(missing.exit_code == 2);
  CHECK(missing.out.empty());
  CHECK_THAT(missing.err, Catch::Matchers::Contains("one.bvh: --animation '1': no animation"));
  const fs::path scene = kCli.write(
      "s.json", "{\"version\": 1, \"characters\": [{\"clip\": \"" + clip.string() + "\"}]}");
  const Run on_scene = kCli.run("check '" + scene.string() + "' --animation 0");
  CHECK(on_scene.exit_code == 2);
  CHECK_THAT(on_scene.err, Catch::Matchers::Contains("is a scene file"));
}

TEST_CASE("a file with several animations is checked whole, one report per animation",
          "[cli][check][animation][data]") {
  const std::string robot = ovoid::test::shared_data("robot_expressive.glb");
  const Run list = kCli.run("check '" + robot + "' --list");
  REQUIRE(list.exit_code == 0);
  CHECK_THAT(list.out, Catch::Matchers::Contains("14 animations"));
  CHECK_THAT(list.out, Catch::Matchers::Contains("12  'Wave'  1.833 s  45 keys"));
  // Under the sanitizers every run checks the first 8 frames of each animation (--frames 0:7;
  // the shortest has 11): the same multi-animation path, its 14 skin sweeps ~6x shorter (the
  // whole file took ~6 min there). The Release run checks every frame.
  const bool sparse = ovoid::test::kSanitizerStride > 1;
  const std::string range = sparse ? " --frames 0:7" : "";
  const fs::path wave_json = kCli.path() / "wave.json", index_json = kCli.path() / "index.json";
  kCli.run("check '" + robot + "' --animation Wave" + range + " --json '" + wave_json.string() +
           "'");
  kCli.run("check '" + robot + "' --animation 12" + range + " --json '" + index_json.string() +
           "'");
  const nlohmann::json wave = nlohmann::json::parse(slurp(wave_json));
  CHECK(wave["animation"] == "Wave");
  CHECK(wave["frames"] == (sparse ? 8 : 45));
  nlohmann::json by_index = nlohmann::json::parse(slurp(index_json));
  nlohmann::json wave_copy = wave;
  wave_copy["stats"].erase("seconds");
  by_index["stats"].erase("seconds");
  CHECK(by_index == wave_copy);
  const fs::path all_json = kCli.path() / "all.json";
  kCli.run("check '" + robot + "'" + range + " --json '" + all_json.string() + "'");
  const nlohmann::json all = nlohmann::json::parse(slurp(all_json));
  REQUIRE(all["animations"].size() == 14);
  CHECK(all["animations"][12]["animation"] == "Wave");
  CHECK(all["animations"][12]["frames"] == wave["frames"]);
  CHECK(all["animations"][12]["collisions"] == wave["collisions"]);
}

TEST_CASE("check's report says 'pair' and 'frame' for one and no empty 'decided by'",
          "[cli][check]") {
  const std::string clips = std::string(OVOID_SOURCE_DIR) + "/assets/clips/";
  const Run clap = kCli.run("check '" + clips + "demo_clap.json'");
  CAPTURE(clap.out, clap.err);
  REQUIRE(clap.exit_code == 1);
  CHECK_THAT(clap.out, Catch::Matchers::Contains("1 colliding pair in 9 frames:"));
  const Run walk = kCli.run("check '" + clips + "demo_walk.json'");
  CAPTURE(walk.out, walk.err);
  REQUIRE(walk.exit_code == 0);
  CHECK_THAT(walk.out, Catch::Matchers::Contains("no interpenetration"));
  CHECK_THAT(walk.err, Catch::Matchers::Contains("(0 pairs classified, 0 reused)"));
  CHECK_THAT(walk.err, !Catch::Matchers::Contains("decided by"));
}
