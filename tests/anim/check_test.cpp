// The frame loop against analytic answers and against brute force.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "anim/check.h"
#include "anim/report.h"
#include "anim/scene.h"
#include "core/classify.h"
#include "tests/support/shared_data.h"
#include "tests/support/temp_files.h"
#include "tests/support/two_bone_arm.h"

namespace {

using namespace ovoid::anim;

// The two-bone arm (tests/support/two_bone_arm.h). A torso ellipsoid T with radii D = (3, 6, 2) at
// the origin; a shoulder at (4, 5, 0); upper arm 3 long down to the elbow, forearm 3 long. The
// shoulder turns the arm inward by φ about z (rotation Rz(-φ)) and the elbow turns back by Rz(+φ),
// so the forearm stays vertical: its ellipsoid, radii k·D with k = 1/4 and axes aligned with T's,
// is T scaled by k and moved to c(φ) = (4 - 3 sin φ, 3.5 - 3 cos φ, 0). Two aligned ellipsoids E
// and c + kE meet iff c ∈ E - kE = (1 + k)E, i.e. iff |D⁻¹ c(φ)| <= 1 + k — the hand computation
// below.
constexpr double kFps = 30.0;
constexpr int kFrames = 61;
constexpr double kMaxAngle = 60.0 * M_PI / 180.0;
constexpr double kScale = 0.25;

double fold_angle(int frame) {
  return kMaxAngle * (1.0 - std::abs(frame - 30) / 30.0);
}

/// |D⁻¹ c(φ)|² - (1 + k)²: <= 0 exactly when the forearm meets the torso.
double forearm_gap(int frame) {
  const double phi = fold_angle(frame);
  const double x = 4 - 3 * std::sin(phi), y = 3.5 - 3 * std::cos(phi);
  return (x / 3) * (x / 3) + (y / 6) * (y / 6) - (1 + kScale) * (1 + kScale);
}

Scene arm_scene(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation) {
  std::vector<ovoid::test::ArmKey> keys;
  for (int k = 0; k < kFrames; ++k) keys.push_back({k / kFps, fold_angle(k)});
  return ovoid::test::two_bone_arm(kFps, (kFrames - 1) / kFps, keys, kScale, translation, rotation);
}

const PairSummary* find_pair(const CheckResult& r, const std::string& a, const std::string& b) {
  for (const PairSummary& p : r.collisions) {
    if (r.names[p.a] == a && r.names[p.b] == b) return &p;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("a two-bone arm folding onto the torso collides at the hand-computed frames",
          "[anim][step]") {
  int first = -1, last = -1;
  for (int k = 0; k < kFrames; ++k) {
    CAPTURE(k, forearm_gap(k));
    REQUIRE(std::abs(forearm_gap(k)) > 1e-6);  // premise: no frame sits on the tangency
    if (forearm_gap(k) < 0) {
      if (first < 0) first = k;
      REQUIRE((last < 0 || last == k - 1));  // the colliding frames form one interval
      last = k;
    }
  }
  REQUIRE(first > 0);
  REQUIRE(last < kFrames - 1);
  const CheckResult r =
      check_scene(arm_scene(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()), {});
  const PairSummary* p = find_pair(r, "ForeArm", "Torso");
  REQUIRE(p != nullptr);
  REQUIRE(p->intervals.size() == 1);
  CHECK(p->intervals[0].first == first);
  CHECK(p->intervals[0].second == last);
  CHECK(p->deepest_frame == 30);  // the fold is deepest at full angle
  CHECK(p->min_scale < 1.0);
  CHECK(p->max_depth > 0.0);
  // Parent–child bones are skipped, and listed with the reason.
  bool upper_fore_skipped = false;
  for (const SkippedPair& s : r.skipped) {
    if (r.names[s.a] == "ForeArm" && r.names[s.b] == "UpperArm")
      upper_fore_skipped = s.reason == "parent-child";
  }
  CHECK(upper_fore_skipped);
}

TEST_CASE("the report is unchanged by a common rigid motion of the whole scene", "[anim][step]") {
  const CheckResult base =
      check_scene(arm_scene(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()), {});
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized();
  const CheckResult moved = check_scene(arm_scene(Eigen::Vector3d(120.5, -40.25, 33), q), {});
  REQUIRE(base.collisions.size() == moved.collisions.size());
  REQUIRE(base.skipped.size() == moved.skipped.size());
  for (size_t i = 0; i < base.collisions.size(); ++i) {
    const PairSummary &p = base.collisions[i], &m = moved.collisions[i];
    CAPTURE(base.names[p.a], base.names[p.b]);
    CHECK(base.names[p.a] == moved.names[m.a]);
    CHECK(p.intervals == m.intervals);
    CHECK(p.deepest_frame == m.deepest_frame);
    CHECK_THAT(m.min_scale, Catch::Matchers::WithinAbs(p.min_scale, 1e-9));
    CHECK_THAT(m.max_depth,
               Catch::Matchers::WithinAbs(p.max_depth, 1e-9 * (1 + std::abs(p.max_depth))));
    // The contact point moves with the scene.
    const Eigen::Vector3d expected = Eigen::Vector3d(120.5, -40.25, 33) + q * p.point;
    CHECK((m.point - expected).norm() < 1e-8);
  }
}

namespace {

/// Checks every frame of `scene` in [first, last] both ways: the loop (broad phase, skips, reuse)
/// and brute force over every pair not skipped, classify on each. Returns the frames compared.
int compare_with_brute_force(const Scene& scene, int first, int last) {
  CheckOptions options;
  options.first_frame = first;
  options.last_frame = last;
  std::map<int, std::set<std::pair<std::string, std::string>>> brute;
  std::vector<std::string> names;
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    for (int e = 0; e < static_cast<int>(scene.characters[c].rig.ellipsoids.size()); ++e) {
      names.push_back(scene.ellipsoid_name(c, e));
    }
  }
  std::vector<std::vector<ovoid::Ellipsoid>> frames;
  options.observe = [&](int, const std::vector<std::vector<Eigen::Affine3d>>&,
                        const std::vector<ovoid::Ellipsoid>& world) { frames.push_back(world); };
  // The per-frame report `ovoid render` draws from: the frame's colliding pairs, sorted by names,
  // each with the certified relation of the frame's ellipsoids.
  std::map<int, std::set<std::pair<std::string, std::string>>> observed;
  long contacts_wrong = 0;
  const double r_tolerance = default_tolerance(scene).depth;
  options.observe_contacts = [&](int frame, const std::vector<FrameContact>& contacts) {
    std::set<std::pair<std::string, std::string>>& set = observed[frame];
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      const FrameContact& c = contacts[k];
      set.insert({names[c.a], names[c.b]});
      const std::vector<ovoid::Ellipsoid>& world = frames.back();
      contacts_wrong +=
          !(names[c.a] < names[c.b]) ||
          c.relation != ovoid::classify(world[c.a], world[c.b]).relation ||
          c.collision != (c.relation == ovoid::Relation::Overlapping &&
                          ovoid::contact(world[c.a], world[c.b]).depth > r_tolerance) ||
          (k > 0 && !(std::tie(names[contacts[k - 1].a], names[contacts[k - 1].b]) <
                      std::tie(names[c.a], names[c.b])));
    }
    if (set.empty()) observed.erase(frame);
  };
  const CheckResult r = check_scene(scene, options);
  // The pairs never checked come from the pair filter alone, not from check_scene's result.
  std::set<std::pair<std::string, std::string>> skipped;
  const PairFilter filter = scene_pair_filter(scene);
  for (const SkippedPair& s : filter.skipped()) skipped.insert({names[s.a], names[s.b]});
  long pairs = 0, colliding = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    for (size_t i = 0; i < names.size(); ++i) {
      for (size_t j = i + 1; j < names.size(); ++j) {
        std::pair<std::string, std::string> key = std::minmax(names[i], names[j]);
        if (skipped.count(key)) continue;
        ++pairs;
        if (ovoid::collides(ovoid::classify(frames[f][i], frames[f][j]).relation)) {
          brute[first + static_cast<int>(f)].insert(key);
          ++colliding;
        }
      }
    }
  }
  // Collisions and contacts together are the frames where a pair's ellipsoids meet.
  std::map<int, std::set<std::pair<std::string, std::string>>> looped;
  for (const auto* list : {&r.collisions, &r.contacts}) {
    for (const PairSummary& p : *list) {
      for (const auto& [a, b] : p.intervals) {
        for (int k = a; k <= b; ++k) looped[k].insert({r.names[p.a], r.names[p.b]});
      }
    }
  }
  INFO(scene.path << ": " << pairs << " pair-frames, " << colliding << " colliding");
  CHECK(colliding > 0);  // the sample means something
  CHECK(looped == brute);
  CHECK(observed == brute);
  CHECK(contacts_wrong == 0);
  return static_cast<int>(frames.size());
}

}  // namespace

TEST_CASE("broad phase and skips give brute force's colliding pairs on the shared clips",
          "[anim][step][data]") {
  const std::string clip = ovoid::test::shared_data("cmu_131_01_mj_start_walk_stop.bvh");
  CHECK(compare_with_brute_force(scene_from_clip(clip), 150, 450) == 301);
  const std::string boxing = ovoid::test::shared_data("boxing_toes.bvh");
  CHECK(compare_with_brute_force(scene_from_clip(boxing), 2250, 2450) == 201);
}

TEST_CASE("broad phase and skips give brute force's pairs in a two-character scene",
          "[anim][step][data]") {
  const std::string lead = ovoid::test::shared_data("cmu_60_10_salsa_lead_scaled.bvh");
  const std::string follow = ovoid::test::shared_data("cmu_61_10_salsa_follow_scaled.bvh");
  const std::string path = ovoid::test::TempDir("anim").write(
      "salsa.json",
      "{\"version\": 1, \"units\": \"m\", \"characters\": [{\"name\": \"lead\", \"clip\": \"" +
          lead + "\"}, {\"name\": \"follow\", \"clip\": \"" + follow + "\"}]}");
  const Scene scene = load_scene(path);
  CHECK(compare_with_brute_force(scene, 600, 700) == 101);
}

namespace {
/// The height of a scene's first character in its rest pose (its bones' extent), file units.
double walk_size(const Scene& scene) {
  const Skeleton& skeleton = scene.characters[0].character.skeleton;
  const std::vector<Eigen::Affine3d> world = forward_kinematics(skeleton, rest_pose(skeleton));
  Eigen::AlignedBox3d box;
  for (const Eigen::Affine3d& w : world) box.extend(w.translation());
  return box.diagonal().norm();
}
}  // namespace

TEST_CASE("a big frame's pairs on several threads give the same report and counters as one",
          "[anim][step][threads]") {
  // Five copies of the shipped walk, each a few centimetres from the last and a little turned,
  // so that the frames hold more than kParallelPairs checked pairs across the characters.
  const Scene walk = scene_from_clip(std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_walk.bvh");
  Scene scene = walk;
  scene.characters.clear();
  for (int c = 0; c < 5; ++c) {
    SceneCharacter one = walk.characters[0];
    one.name = "walker" + std::to_string(c);
    one.translation = Eigen::Vector3d(0.03 * c, 0.0, 0.02 * c) * walk_size(walk);
    one.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * c, Eigen::Vector3d::UnitY()));
    scene.characters.push_back(one);
  }
  for (const bool discrete : {true, false}) {
    CAPTURE(discrete);
    CheckOptions one;
    one.discrete = discrete;
    CheckOptions three = one;
    three.threads = 3;
    const CheckResult a = check_scene(scene, one);
    const CheckResult b = check_scene(scene, three);
    const int frames = a.last_frame - a.first_frame + 1;
    // Pairs answered (classified or reused) a frame: the checked candidates, split when >= 256.
    REQUIRE((a.stats.classified + a.stats.reused) / frames >= static_cast<long>(kParallelPairs));
    REQUIRE(a.stats.classified > 0);
    CHECK(b.stats.classified == a.stats.classified);
    CHECK(b.stats.reused == a.stats.reused);
    CHECK(b.stats.contacts == a.stats.contacts);
    CHECK(b.stats.decided_by == a.stats.decided_by);
    nlohmann::json ra = report_json(a, scene.path, 0.0), rb = report_json(b, scene.path, 0.0);
    ra["stats"].erase("seconds");
    rb["stats"].erase("seconds");
    CHECK(ra.dump() == rb.dump());
    CHECK(!a.collisions.empty());
  }
}
