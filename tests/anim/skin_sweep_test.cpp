// Skin pairs between frames (anim/skin_sweep.h): a constructed crossing only between keys
// (assets/skinned/demo_swing.glb, closed form in demo_swing_expected.json), the bounding
// ellipsoids' claim checked on the deformed skin at instants between frames, and on the shared
// characters no pair the skin does not show: the clean robot animations stay clean, and every
// instant the report gives on Cesium Man is a crossing of the brute force's.
#include <catch2/catch.hpp>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "anim/check.h"
#include "anim/pose.h"
#include "anim/scene.h"
#include "anim/skin.h"
#include "anim/skin_check.h"
#include "anim/skin_stage.h"
#include "anim/skin_sweep.h"
#include "core/enclose.h"
#include "testkit/skin_brute_force.h"
#include "tests/support/shared_data.h"

namespace {

using namespace ovoid::anim;

const std::string kSwing = std::string(OVOID_SOURCE_DIR) + "/assets/skinned/demo_swing.glb";
const std::string kSwingExpected =
    std::string(OVOID_SOURCE_DIR) + "/assets/skinned/demo_swing_expected.json";
const std::string kReach = std::string(OVOID_SOURCE_DIR) + "/assets/skinned/demo_reach.glb";

using Times = std::vector<std::pair<double, double>>;
using Key = std::pair<std::string, std::string>;

Key key_of(const std::string& x, const std::string& y) {
  return x < y ? Key{x, y} : Key{y, x};
}

Times read_times(const nlohmann::json& list) {
  Times out;
  for (const nlohmann::json& t : list) out.push_back({t[0].get<double>(), t[1].get<double>()});
  return out;
}

bool inside(const Times& outer, double t0, double t1, double slack) {
  for (const auto& o : outer)
    if (o.first - slack <= t0 && t1 <= o.second + slack) return true;
  return false;
}

/// Runs the frame loop's skin stage and sweep on `scene` at `fps` (as check_scene does), and
/// for every swept interval checks at `steps` instants inside it that every vertex of every
/// region lies in its bounding ellipsoid. Returns the vertex-instants checked.
long check_bounds_hold(const Scene& scene, double fps, int steps) {
  ScenePoser poser(scene);
  std::vector<std::string> names = poser.names();
  SkinStage stage(scene, names, false);
  REQUIRE(stage.any());
  const NameOrder order(names);
  const SceneCharacter& ch = scene.characters.front();
  SkinSweep sweep(scene, stage, order, fps, ch.clip_data.start);
  const Skin skin = import_skin(ch.clip_path, ch.character);
  std::vector<Eigen::Vector3d> positions;
  long checked = 0;
  double worst = 0;
  sweep.observe_bounds([&](int c, double tau0, double tau1,
                           const std::function<ovoid::Ellipsoid(int, double)>& bound) {
    REQUIRE(c == 0);
    for (int i = 1; i < steps; ++i) {
      const double tau = tau0 + (tau1 - tau0) * i / steps;
      deform(
          skin,
          forward_kinematics(ch.character.skeleton,
                             sample(ch.character.skeleton, ch.clip_data, ch.clip_data.start + tau),
                             ch.placement()),
          positions);
      for (size_t r = 0; r < skin.regions.size(); ++r) {
        const ovoid::Ellipsoid f = bound(static_cast<int>(r), tau);
        for (int v : skin.regions[r].vertices) {
          const double level = f.level(positions[v]);
          worst = std::max(worst, level);
          // The claim is on the exact level; the computed one is within its rounding bound.
          CHECK(level <= 1 + ovoid::level_error_bound(f));
          ++checked;
        }
      }
    }
  });
  SkinStats stats;
  const int frames = ch.clip_data.frame_count(fps);
  for (int k = 0; k < frames; ++k) {
    poser.pose_frame(k, fps, true);
    stage.check_frame(poser.joints(), stats);
    sweep.frame(k, poser.joints());
  }
  std::cout << scene.path << " at " << fps << " fps: " << checked
            << " vertex-instants between frames, the largest level in the bounding ellipsoids "
            << worst << "\n";
  return checked;
}

}  // namespace

TEST_CASE(
    "a skin crossing only between two keys: the sampled check sees nothing, the sweep "
    "reports it between frames with its times",
    "[anim][skin][sweep]") {
  std::ifstream in(kSwingExpected);
  REQUIRE(in);
  const nlohmann::json expected = nlohmann::json::parse(in);
  const Times capsules = read_times(expected.at("capsules"));
  const Times deep = read_times(expected.at("deep"));
  REQUIRE(capsules.size() == 2);
  const Scene scene = scene_from_clip(kSwing);
  CheckOptions options;
  options.fps = 2;  // the keys: 0, 0.5 and 1 s, each clear

  options.discrete = true;
  const CheckResult sampled = check_scene(scene, options);
  CHECK(sampled.frames == 3);
  CHECK(sampled.collisions.empty());
  CHECK(sampled.contacts.empty());
  bool tunnelling = false;
  for (const std::string& w : sampled.warnings) tunnelling |= w.find("tunnelling") != w.npos;
  CHECK(tunnelling);

  options.discrete = false;
  const CheckResult r = check_scene(scene, options);
  CHECK(r.contacts.empty());
  REQUIRE(r.collisions.size() == 1);
  const PairSummary& p = r.collisions.front();
  CHECK(r.names[p.a] == "Chest");
  CHECK(r.names[p.b] == "RightForeArm");
  CHECK(p.skin);
  CHECK(p.intervals.empty());
  CHECK(p.deepest_frame == -1);
  // One run of crossing instants in each half of the swing: each inside the capsules' overlap
  // (where alone the inscribed skin can cross), each meeting the deep part (where it must).
  REQUIRE(p.times.size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    CHECK(inside({capsules[i]}, p.times[i].first, p.times[i].second, 1e-9));
    CHECK(p.times[i].first <= deep[i].second);
    CHECK(p.times[i].second >= deep[i].first);
  }
  CHECK(inside(capsules, p.deepest_time, p.deepest_time, 1e-9));
  CHECK(p.max_depth > r.tolerance);
  for (const std::string& w : r.warnings) CHECK(w.find("tunnelling") == w.npos);
  CHECK(r.skin_sweep.intervals == 2);
  CHECK(r.skin_sweep.instants > 0);

  // At the rate of 30 fps the frames see it too; the continuous times hold those frames.
  options.fps = 30;
  const CheckResult dense = check_scene(scene, options);
  REQUIRE(dense.collisions.size() == 1);
  const PairSummary& q = dense.collisions.front();
  CHECK_FALSE(q.intervals.empty());
  for (const auto& [first, last] : q.intervals)
    CHECK(inside(q.times, dense.time_of(first), dense.time_of(last), 0));
  for (const auto& t : q.times) CHECK(inside(capsules, t.first, t.second, 1e-9));
}

TEST_CASE("the skin's bounding ellipsoids hold every vertex at instants between frames",
          "[anim][skin][sweep]") {
  CHECK(check_bounds_hold(scene_from_clip(kSwing), 2, 16) > 0);
  CHECK(check_bounds_hold(scene_from_clip(kReach), 30, 8) > 0);
}

TEST_CASE("the shared skinned characters' bounding ellipsoids hold the skin between frames",
          "[anim][skin][sweep][data]") {
  const std::string cesium = ovoid::test::shared_data("cesium_man.glb");
  const std::string robot = ovoid::test::shared_data("robot_expressive.glb");
  CHECK(check_bounds_hold(scenes_from_clip(cesium, "").front(), 0.5 * 24, 8) > 0);
  for (const char* animation : {"Wave", "Dance"})
    CHECK(check_bounds_hold(scenes_from_clip(robot, animation).front(), 10, 4) > 0);
}

TEST_CASE("the robot's clean animations stay clean between frames", "[anim][skin][sweep][data]") {
  const std::string robot = ovoid::test::shared_data("robot_expressive.glb");
  for (const char* animation :
       {"Death", "Idle", "No", "Sitting", "Standing", "ThumbsUp", "Wave", "Yes"}) {
    const Scene scene = scenes_from_clip(robot, animation).front();
    // Under the sanitizers the first 1 / kSanitizerStride of each animation's frames (at least
    // 2: one swept interval), the same sweep on every animation; every frame in Release.
    CheckOptions options;
    options.last_frame =
        (scene.characters[0].clip_data.frame_count() - 1) / ovoid::test::kSanitizerStride;
    const CheckResult r = check_scene(scene, options);
    INFO(animation);
    CHECK(r.frames == options.last_frame + 1);
    CHECK(r.continuous);
    CHECK(r.collisions.empty());
    CHECK(r.contacts.empty());
    CHECK(r.skin_sweep.intervals == r.frames - 1);
    for (const std::string& w : r.warnings) CHECK(w.find("tunnelling") == w.npos);
  }
}

TEST_CASE(
    "Cesium Man: every crossing the sweep reports between frames is the brute force's, "
    "and a dense check at 10x the frames finds the reported pairs",
    "[anim][skin][sweep][data]") {
  const std::string path = ovoid::test::shared_data("cesium_man.glb");
  const Scene scene = scenes_from_clip(path, "").front();
  const CheckResult r = check_scene(scene, {});
  const SceneCharacter& ch = scene.characters.front();
  const Character& character = ch.character;
  const Rig rig = build_rig(character, RigKind::Auto);
  SkinChecker checker = prepare_skin_checker(character, rig, import_skin(path, character));
  const ovoid::test::BruteForceSkin pairs = ovoid::test::brute_force_pairs(character, checker.skin);
  auto name = [&](int region) {
    return character.skeleton.joints[checker.skin.regions[region].joint].name;
  };
  auto brute_at = [&](double seconds) {
    check_skin_frame(
        checker,
        forward_kinematics(character.skeleton, sample(character.skeleton, ch.clip_data, seconds)),
        false);
    std::set<std::pair<std::string, std::string>> out;
    for (const auto& [a, b] :
         ovoid::test::brute_force_hits(checker.skin, checker.positions, pairs.checked))
      out.insert(key_of(name(a), name(b)));
    return out;
  };
  // Every run's first and last instant is an instant where the report saw the skin cross.
  std::set<std::pair<std::string, std::string>> reported;
  long instants = 0;
  for (const auto* list : {&r.collisions, &r.contacts}) {
    for (const PairSummary& p : *list) {
      REQUIRE(p.skin);
      const std::pair<std::string, std::string> key = key_of(r.names[p.a], r.names[p.b]);
      reported.insert(key);
      for (const auto& t : p.times) {
        for (double s : {t.first, t.second}) {
          ++instants;
          INFO(key.first << "-" << key.second << " at " << s << " s");
          CHECK(brute_at(s).count(key) == 1);
        }
      }
    }
  }
  // 10 instants per frame interval, decided by the checker (equal to the brute force at every
  // frame: skin_data_test.cpp): its pairs are the report's, and its crossing instants outside
  // the report's times (what the rule can miss) are counted.
  auto checker_at = [&](double seconds) {
    const SkinFrameResult frame = check_skin_frame(
        checker,
        forward_kinematics(character.skeleton, sample(character.skeleton, ch.clip_data, seconds)),
        false);
    std::set<Key> out;
    for (const SkinHit& h : frame.hits) out.insert(key_of(name(h.a), name(h.b)));
    return out;
  };
  const int stride = ovoid::test::kSanitizerStride;
  long dense = 0, outside = 0;
  std::set<Key> brute_pairs;
  for (int i = 0; i <= 10 * (r.frames - 1); i += stride) {
    const double s = r.time_of(0) + i / (10 * r.fps);
    for (const auto& key : checker_at(s)) {
      ++dense;
      brute_pairs.insert(key);
      bool covered = false;
      for (const auto* list : {&r.collisions, &r.contacts}) {
        for (const PairSummary& p : *list) {
          if (key_of(r.names[p.a], r.names[p.b]) == key) covered |= inside(p.times, s, s, 1e-9);
        }
      }
      outside += !covered;
    }
  }
  std::cout << "Cesium Man: " << instants << " reported instants confirmed; " << dense
            << " dense (10x) pair-instants, " << outside << " outside the report's times\n";
  CHECK(instants > 0);
  if (stride == 1) CHECK(brute_pairs == reported);
}
