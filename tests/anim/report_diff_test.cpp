// Reports against a baseline (anim/report_diff.h) on a shipped clip and the same clip with an
// injected error: the left wrist driven into the torso by two-bone IK over frames 20..29
// (tests/support/arm_ik.h), the clip's keys of those frames replaced. The diff of the two reports
// must be exactly the new collisions of the left arm in those frames; swapped it gives them as
// fixed; a report against itself gives nothing; a renamed bone is matched and reported.
#include "anim/report_diff.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <set>

#include "anim/check.h"
#include "anim/report.h"
#include "anim/rig.h"
#include "anim/scene.h"
#include "core/error.h"
#include "tests/support/arm_ik.h"

namespace {

using namespace ovoid::anim;
using nlohmann::json;

const std::string kWalk = std::string(OVOID_SOURCE_DIR) + "/assets/clips/demo_walk.json";
constexpr int kFirstInjected = 20, kLastInjected = 29;

json report_of(const Scene& scene) {
  return report_json(check_scene(scene, CheckOptions{}), "walk.json", 0.0);
}

/// The walk with the left wrist at the Spine ellipsoid's centre in frames 20..29.
Scene injected_walk() {
  Scene scene = load_scene(kWalk);
  SceneCharacter& c = scene.characters.at(0);
  const Skeleton& skeleton = c.character.skeleton;
  const int shoulder = *skeleton.find_joint("LeftArm"), elbow = *skeleton.find_joint("LeftForeArm"),
            wrist = *skeleton.find_joint("LeftHand");
  const RigEllipsoid* spine = nullptr;
  for (const RigEllipsoid& e : c.rig.ellipsoids)
    if (e.name == "Spine") spine = &e;
  REQUIRE(spine != nullptr);
  Clip& clip = c.clip_data;
  for (int k = kFirstInjected; k <= kLastInjected; ++k) {
    for (int joint : {shoulder, elbow}) {
      // A BVH clip keys every joint's rotation at every frame: key k is frame k.
      REQUIRE(clip.tracks[joint].rotation.times.size() > static_cast<std::size_t>(k));
      REQUIRE(std::abs(clip.tracks[joint].rotation.times[k] - (clip.start + k / clip.fps)) < 1e-9);
    }
    Pose pose = sample(skeleton, clip, clip.start + k / clip.fps);
    std::vector<Similarity> world;
    forward_kinematics_similarity(skeleton, pose, Similarity{}, world);
    const Eigen::Vector3d target = world_ellipsoid(world[spine->joint], *spine).center();
    ovoid::test::reach(skeleton, pose, shoulder, elbow, wrist, target);
    clip.tracks[shoulder].rotation.values[k] = pose[shoulder].rotation;
    clip.tracks[elbow].rotation.values[k] = pose[elbow].rotation;
  }
  return scene;
}

bool left_arm(const std::string& name) {
  return name == "LeftArm" || name == "LeftForeArm" || name == "LeftHand";
}

}  // namespace

TEST_CASE("a wrist driven into the torso gives exactly the new collisions of that arm",
          "[anim][diff]") {
  const json clean = report_of(load_scene(kWalk));
  const json hurt = report_of(injected_walk());
  REQUIRE(clean["collisions"].empty());  // the demo walk is clean: everything after is injected
  REQUIRE_FALSE(hurt["collisions"].empty());

  const ReportDiff diff = diff_reports(clean, "clean.json", hurt, "hurt.json");
  REQUIRE(diff.animations.size() == 1);
  const AnimationDiff& a = diff.animations[0];
  CHECK(diff.regression());
  CHECK(a.renames.empty());
  CHECK(a.names_only_in_old.empty());
  CHECK(a.names_only_in_new.empty());
  std::set<std::pair<std::string, std::string>> pairs;
  bool hand_in_spine = false;
  for (const PairChange& c : a.collisions) {
    CAPTURE(c.a, c.b, intervals_text(c.new_intervals));
    CHECK(c.kind == PairChangeKind::New);
    CHECK((left_arm(c.a) || left_arm(c.b)));
    for (const auto& [first, last] : c.new_intervals) {
      CHECK(first >= kFirstInjected);
      CHECK(last <= kLastInjected);
    }
    CHECK(c.frames_added == c.new_intervals);
    CHECK(c.new_depth > hurt["tolerance"].get<double>());
    pairs.insert({c.a, c.b});
    if (c.a == "LeftHand" && c.b == "Spine") {
      hand_in_spine = true;
      CHECK(c.new_intervals == FrameIntervals{{kFirstInjected, kLastInjected}});
    }
  }
  CHECK(hand_in_spine);
  std::cout << "injected frames " << kFirstInjected << "-" << kLastInjected << ": "
            << a.collisions.size() << " new collisions:";
  for (const PairChange& c : a.collisions)
    std::cout << " " << c.a << "-" << c.b << " " << intervals_text(c.new_intervals);
  std::cout << "; " << a.contacts.size() << " contact changes\n";
  // The new collisions are exactly the NEW report's collisions (none was there before).
  CHECK(pairs.size() == hurt["collisions"].size());
  for (const json& p : hurt["collisions"]) CHECK(pairs.count({p["a"], p["b"]}) == 1);
  // Contacts that moved are the left arm's too, and only within the injected frames.
  for (const PairChange& c : a.contacts) {
    CAPTURE(c.a, c.b);
    CHECK((left_arm(c.a) || left_arm(c.b)));
    for (const FrameIntervals* v : {&c.frames_added, &c.frames_removed}) {
      for (const auto& [first, last] : *v) {
        CHECK(first >= kFirstInjected - 1);
        CHECK(last <= kLastInjected + 1);
      }
    }
  }
  CHECK(regression_summary(a).find("new collision LeftHand-Spine frames 20-29") !=
        std::string::npos);

  SECTION("swapped, the same pairs are fixed and nothing regresses") {
    const ReportDiff back = diff_reports(hurt, "hurt.json", clean, "clean.json");
    REQUIRE(back.animations.size() == 1);
    CHECK_FALSE(back.regression());
    REQUIRE(back.animations[0].collisions.size() == a.collisions.size());
    for (std::size_t i = 0; i < a.collisions.size(); ++i) {
      const PairChange& f = back.animations[0].collisions[i];
      CHECK(f.kind == PairChangeKind::Fixed);
      CHECK(f.a == a.collisions[i].a);
      CHECK(f.b == a.collisions[i].b);
      CHECK(f.old_intervals == a.collisions[i].new_intervals);
      CHECK(f.frames_removed == a.collisions[i].new_intervals);
    }
    CHECK(back.animations[0].contacts.size() == a.contacts.size());
  }
  SECTION("identical reports give nothing") {
    for (const json* r : {&clean, &hurt}) {
      const ReportDiff same = diff_reports(*r, "a.json", *r, "b.json");
      CHECK_FALSE(same.regression());
      CHECK(same.animations.at(0).empty());
      CHECK(diff_text(same).find("no change") != std::string::npos);
      CHECK(diff_json(same)["animations"][0]["collisions"].empty());
    }
  }
  SECTION("a renamed bone is matched by its pairs and reported, its pairs under the new name") {
    std::string text = hurt.dump();
    for (std::size_t at = text.find("\"LeftHand\""); at != std::string::npos;
         at = text.find("\"LeftHand\"", at))
      text.replace(at, 10, "\"L_Hand\"");
    const json renamed = json::parse(text);
    const ReportDiff same = diff_reports(hurt, "hurt.json", renamed, "renamed.json");
    REQUIRE(same.animations.at(0).renames.size() == 1);
    CHECK(same.animations[0].renames[0].old_name == "LeftHand");
    CHECK(same.animations[0].renames[0].new_name == "L_Hand");
    CHECK(same.animations[0].collisions.empty());
    CHECK(same.animations[0].contacts.empty());
    CHECK_FALSE(same.regression());
    CHECK(diff_text(same).find("renamed: LeftHand -> L_Hand") != std::string::npos);
    // Against the clean walk, the new collision is reported under the new name.
    const ReportDiff d = diff_reports(clean, "clean.json", renamed, "renamed.json");
    CHECK(d.animations.at(0).renames.size() == 1);
    bool found = false;
    for (const PairChange& c : d.animations[0].collisions)
      found |= c.kind == PairChangeKind::New && c.a == "L_Hand" && c.b == "Spine";
    CHECK(found);
  }
}

TEST_CASE("a collision deeper by more than the depth tolerance is a regression, shallower not",
          "[anim][diff]") {
  const json hurt = report_of(injected_walk());
  const double tolerance = hurt["tolerance"].get<double>();
  REQUIRE(tolerance > 0);
  // The first collision seen at sampled frames (the continuous check also lists pairs met only
  // between frames, with no intervals, as the arm swings into the injected pose).
  std::size_t first = 0;
  while (first < hurt["collisions"].size() && hurt["collisions"][first]["intervals"].empty())
    ++first;
  REQUIRE(first < hurt["collisions"].size());
  auto with_depth_change = [&](double by) {
    json changed = hurt;
    changed["collisions"][first]["max_depth"] =
        hurt["collisions"][first]["max_depth"].get<double>() + by;
    return diff_reports(hurt, "old.json", changed, "new.json");
  };
  const ReportDiff deeper = with_depth_change(1.5 * tolerance);
  REQUIRE(deeper.animations[0].collisions.size() == 1);
  CHECK(deeper.animations[0].collisions[0].deeper);
  CHECK(deeper.regression());
  const ReportDiff shallower = with_depth_change(-1.5 * tolerance);
  REQUIRE(shallower.animations[0].collisions.size() == 1);
  CHECK(shallower.animations[0].collisions[0].shallower);
  CHECK_FALSE(shallower.regression());
  CHECK(with_depth_change(0.5 * tolerance).animations[0].collisions.empty());
  DiffOptions strict;
  strict.depth_tolerance = 0.25 * tolerance;
  json changed = hurt;
  changed["collisions"][first]["max_depth"] =
      hurt["collisions"][first]["max_depth"].get<double>() + 0.5 * tolerance;
  CHECK(diff_reports(hurt, "old.json", changed, "new.json", strict).regression());

  SECTION("grown and shrunk intervals are the frames gained and lost") {
    json moved = hurt;
    moved["collisions"][first]["intervals"] =
        json::array({json::array({18, 25}), json::array({40, 41})});
    const ReportDiff d = diff_reports(hurt, "old.json", moved, "new.json");
    const PairChange& c = d.animations.at(0).collisions.at(0);
    CHECK(c.kind == PairChangeKind::Changed);
    const FrameIntervals old_frames = c.old_intervals;
    REQUIRE_FALSE(old_frames.empty());
    CHECK(c.frames_added == FrameIntervals{{18, old_frames.front().first - 1}, {40, 41}});
    CHECK(c.frames_removed == FrameIntervals{{26, old_frames.back().second}});
    CHECK_FALSE(d.regression());  // not deeper, not new: reported, not failed
  }
}

TEST_CASE("reports with several animations are matched by name", "[anim][diff]") {
  const json clean = report_of(load_scene(kWalk)), hurt = report_of(injected_walk());
  auto named = [](json r, const std::string& name) {
    r["animation"] = name;
    return r;
  };
  const json old_doc = {
      {"version", 1},
      {"animations", {named(clean, "walk"), named(clean, "run"), named(clean, "gone")}}};
  const json new_doc = {
      {"version", 1},
      {"animations", {named(clean, "run"), named(hurt, "walk"), named(hurt, "added")}}};
  const ReportDiff d = diff_reports(old_doc, "old.json", new_doc, "new.json");
  REQUIRE(d.animations.size() == 4);
  CHECK(d.animations[0].animation == "run");
  CHECK(d.animations[0].empty());
  CHECK(d.animations[1].animation == "walk");
  CHECK(d.animations[1].regression());
  CHECK(d.animations[2].animation == "added");
  CHECK_FALSE(d.animations[2].in_old);
  CHECK(d.animations[2].regression());  // its collisions are in no baseline
  CHECK(d.animations[3].animation == "gone");
  CHECK_FALSE(d.animations[3].in_new);
  CHECK_FALSE(d.animations[3].regression());
}

TEST_CASE("a document that is not a check report is an error naming the file and field",
          "[anim][diff]") {
  const json clean = report_of(load_scene(kWalk));
  json bad = clean;
  bad["collisions"] = json::array({{{"a", "X"}, {"b", "Y"}, {"intervals", {{5, 2}}}}});
  CHECK_THROWS_WITH(diff_reports(clean, "old.json", bad, "new.json"),
                    Catch::Matchers::Contains("new.json") &&
                        Catch::Matchers::Contains("collisions[0].intervals[0]"));
  CHECK_THROWS_AS(diff_reports(json{{"version", 1}}, "old.json", clean, "new.json"),
                  ovoid::InputError);
  CHECK_THROWS_WITH(diff_reports(json::array(), "old.json", clean, "new.json"),
                    Catch::Matchers::Contains("old.json"));
  json several = {{"version", 1}, {"animations", {clean, {{"animation", "x"}}}}};
  CHECK_THROWS_WITH(diff_reports(clean, "old.json", several, "new.json"),
                    Catch::Matchers::Contains("animations[1].collisions"));
}
