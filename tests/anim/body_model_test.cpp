// The body model (anim/body_model.h) against published proportions, its units, and the human
// rule; the pair rules (anim/pair_policy.h) on a synthetic human and on a CMU skeleton.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>

#include "anim/body_model.h"
#include "anim/pair_filter.h"
#include "anim/pair_policy.h"
#include "anim/scene.h"
#include "core/classify.h"
#include "core/contact.h"
#include "tests/support/arm_ik.h"
#include "tests/support/shared_data.h"

using namespace ovoid::anim;

namespace {

/// A T-pose human in centimetres (Mixamo names), 175 cm tall: joint offsets from Winter's
/// segment fractions (BODY.md §1) of H = 175.
Character synthetic_human() {
  Character c;
  c.path = "synthetic";
  auto add = [&](const std::string& name, const std::string& parent, double x, double y, double z) {
    Joint j;
    j.name = name;
    j.parent = parent.empty() ? -1 : *c.skeleton.find_joint(parent);
    j.rest.translation = Eigen::Vector3d(x, y, z);
    c.skeleton.joints.push_back(j);
  };
  add("Hips", "", 0, 92.75, 0);  // .530 H
  add("Spine", "Hips", 0, 12, 0);
  add("Chest", "Spine", 0, 18, 0);
  add("Neck", "Chest", 0, 21, 0);
  add("Head", "Neck", 0, 10, 0);
  add("HeadTop_End", "Head", 0, 18, 0);
  for (int s : {1, -1}) {
    const std::string p = s > 0 ? "Left" : "Right";
    add(p + "Shoulder", "Chest", s * 6, 18, 0);
    add(p + "Arm", p + "Shoulder", s * 12, 0, 0);
    add(p + "ForeArm", p + "Arm", s * 32.5, 0, 0);   // .186 H
    add(p + "Hand", p + "ForeArm", s * 25.5, 0, 0);  // .146 H
    add(p + "HandIndex1", p + "Hand", s * 10, 0, 2);
    add(p + "HandIndex2", p + "HandIndex1", s * 8, 0, 0);
    add(p + "HandThumb1", p + "Hand", s * 2, 0, 4);
    add(p + "HandThumb2", p + "HandThumb1", s * 4, 0, 3);
    add(p + "UpLeg", "Hips", s * 9, 0, 0);
    add(p + "Leg", p + "UpLeg", 0, -42.9, 0);  // .245 H
    add(p + "Foot", p + "Leg", 0, -43, 0);     // .246 H
    add(p + "ToeBase", p + "Foot", 0, -5, 14);
    add(p + "Toe_End", p + "ToeBase", 0, 0, 6);
  }
  const int n = c.skeleton.size();
  c.is_bone.assign(n, 1);
  c.is_end_site.assign(n, 0);
  for (int j = 0; j < n; ++j) {
    const std::string& name = c.skeleton.joints[j].name;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, "_End") == 0) {
      c.is_bone[j] = 0;
      c.is_end_site[j] = 1;
    }
  }
  c.is_bvh = true;
  return c;
}

int index_of(const Rig& rig, const std::string& name) {
  for (size_t i = 0; i < rig.ellipsoids.size(); ++i) {
    if (rig.ellipsoids[i].name == name) return static_cast<int>(i);
  }
  FAIL("no ellipsoid named " << name);
  return -1;
}

int index_of_part(const Rig& rig, BodyPart part) {
  for (size_t i = 0; i < rig.ellipsoids.size(); ++i) {
    if (rig.ellipsoids[i].part == part) return static_cast<int>(i);
  }
  FAIL("no ellipsoid of part " << to_string(part));
  return -1;
}

/// Ramanujan's perimeter of an ellipse with semi-axes a, b (relative error < 1e-4 here).
double perimeter(double a, double b) {
  return M_PI * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

}  // namespace

TEST_CASE("the stature of a synthetic 175 cm human is estimated within 3 %", "[anim][body]") {
  const StatureEstimate s = estimate_stature(synthetic_human());
  CAPTURE(s.from_legs, s.from_arms, s.from_extent);
  CHECK_THAT(s.from_legs, Catch::Matchers::WithinRel(175.0, 0.01));
  CHECK_THAT(s.from_arms, Catch::Matchers::WithinRel(175.0, 0.01));
  CHECK_THAT(s.height, Catch::Matchers::WithinRel(175.0, 0.03));
}

TEST_CASE("the body model scales with the skeleton's units", "[anim][body]") {
  // Premise: every length of the model is a fraction of a skeleton length or of H, itself a
  // skeleton length; multiplying the rest offsets by 100 (metres to centimetres) multiplies
  // every radius and every centre (in its joint's frame) by 100 and changes no rotation.
  const Character cm = synthetic_human();
  Character m = cm;
  for (Joint& j : m.skeleton.joints) j.rest.translation /= 100.0;
  const BodyModel a = build_body_model(cm), b = build_body_model(m);
  REQUIRE(a.rig.body_model);
  REQUIRE(a.rig.ellipsoids.size() == b.rig.ellipsoids.size());
  CHECK_THAT(a.height, Catch::Matchers::WithinRel(100.0 * b.height, 1e-12));
  for (size_t i = 0; i < a.rig.ellipsoids.size(); ++i) {
    const RigEllipsoid &p = a.rig.ellipsoids[i], &q = b.rig.ellipsoids[i];
    CAPTURE(p.name);
    CHECK((p.radii - 100.0 * q.radii).norm() <= 1e-9 * p.radii.norm());
    CHECK((p.center - 100.0 * q.center).norm() <= 1e-9 * (1 + p.center.norm()));
    CHECK(p.rotation.angularDistance(q.rotation) <= 1e-9);
  }
}

TEST_CASE(
    "the pelvis's front lies at the hip joints' depth behind the iliac spines, its back at the "
    "buttocks",
    "[anim][body]") {
  // Bell, Brand & Pedersen 1989: the hip joint centre 22 % of the inter-spine distance D behind
  // the anterior superior iliac spines and 14 % of D inside each; 9.7 mm of skin over them
  // (.0055 H). The synthetic skeleton's hip joints are 18 cm apart, so D = 25 cm and the front
  // lies 0.22 D + .0055 H ahead of the hip joints; front to back, ANSUR II's buttock depth .140 H.
  // Turned half a turn about the vertical, the skeleton faces the other way: so does its pelvis
  // (forward is the skeleton's own, not an axis of the file).
  // Mirrored (every Left joint renamed Right and back, so that "left" is on the body's right),
  // left × up points backwards: the toes still give forward.
  for (const double turn : {0.0, M_PI, -1.0}) {
    CAPTURE(turn);
    Character c = synthetic_human();
    if (turn < 0) {
      for (Joint& j : c.skeleton.joints) {
        if (j.name.rfind("Left", 0) == 0) {
          j.name = "Right" + j.name.substr(4);
        } else if (j.name.rfind("Right", 0) == 0) {
          j.name = "Left" + j.name.substr(5);
        }
      }
    } else {
      c.skeleton.joints[0].rest.rotation = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY());
    }
    const BodyModel model = build_body_model(c);
    REQUIRE(model.rig.body_model);
    const double h = model.height;
    const Eigen::Vector3d forward(0, 0, 1);  // in the Hips frame: the toes' direction at rest
    double front = -1e300, back = 1e300;
    int pieces = 0;
    for (const RigEllipsoid& e : model.rig.ellipsoids) {
      if (e.part != BodyPart::Pelvis) continue;
      CHECK(e.joint == 0);
      // The extent of the ellipsoid along `forward`: centre ± |D Rᵀ forward|.
      const Eigen::Vector3d local = e.rotation.conjugate() * forward;
      const double reach = (e.radii.asDiagonal() * local).norm();
      front = std::max(front, forward.dot(e.center) + reach);
      back = std::min(back, forward.dot(e.center) - reach);
      ++pieces;
    }
    CHECK(pieces == 2);
    const double spines = 18.0 / 0.72;
    CHECK_THAT(front, Catch::Matchers::WithinAbs(0.22 * spines + 0.0055 * h, 1e-9));
    CHECK_THAT(front - back, Catch::Matchers::WithinAbs(0.140 * h, 1e-9));
  }
}

TEST_CASE("the body model's girths lie in ANSUR II's 5th-95th percentile range",
          "[anim][body][data]") {
  // ANSUR II (Gordon 2014), men, p5-p95 of each girth or breadth divided by the men's mean
  // stature 175.6 cm (BODY.md §2): the model's value / its own H must fall inside. The torso's
  // breadths are fitted to the skeleton's own shoulder and hip joints, so only depths are checked.
  const std::string name =
      GENERATE(as<std::string>{}, "cmu_131_01_mj_start_walk_stop.bvh",
               "cmu_01_01_forward_jumps.bvh", "boxing_toes.bvh", "cmu_60_10_salsa_lead_scaled.bvh");
  CAPTURE(name);
  const Character c = import_character(ovoid::test::shared_data(name));
  const BodyModel model = build_body_model(c);
  REQUIRE(model.human.human);
  REQUIRE(model.rig.body_model);
  const double h = model.height;
  const double stature = 175.6;
  auto in_range = [&](const char* what, double value, double p5, double p95) {
    CAPTURE(what, value * stature, p5, p95);
    CHECK(value >= p5 / stature);
    CHECK(value <= p95 / stature);
  };
  int checked = 0, pelvis_pieces = 0;
  double pelvis_front = -1e300, pelvis_back = 1e300;
  for (const RigEllipsoid& e : model.rig.ellipsoids) {
    const double wide = e.radii.y() / h, deep = e.radii.z() / h;  // the joints do not scale
    CAPTURE(e.name);
    if (e.part == BodyPart::Head) in_range("head breadth", 2 * wide, 14.6, 16.3), ++checked;
    if (e.part == BodyPart::Head) in_range("head length", 2 * deep, 18.8, 21.1);
    if (e.part == BodyPart::Chest) in_range("chest depth", 2 * deep, 21.1, 29.8), ++checked;
    if (e.part == BodyPart::Spine) in_range("waist depth", 2 * deep, 18.8, 30.0);
    if (e.part == BodyPart::Pelvis) {
      // The pelvis's pieces (front and buttocks) share their depth axis: the buttock depth is
      // their union's extent along it.
      const Eigen::Vector3d axis = e.rotation * Eigen::Vector3d::UnitZ();
      pelvis_front = std::max(pelvis_front, (axis.dot(e.center) + e.radii.z()) / h);
      pelvis_back = std::min(pelvis_back, (axis.dot(e.center) - e.radii.z()) / h);
      ++pelvis_pieces;
    }
    if (e.part == BodyPart::UpperArm)
      in_range("biceps circumference", perimeter(wide, deep), 30.3, 41.8), ++checked;
    if (e.part == BodyPart::Thigh && e.name.find('#') == std::string::npos)
      in_range("thigh circumference", perimeter(wide, deep), 53.2, 72.3), ++checked;
    if (e.part == BodyPart::Shin && e.name.find('#') == std::string::npos)
      in_range("calf circumference", perimeter(wide, deep), 34.6, 44.3), ++checked;
    if (e.part == BodyPart::Neck) in_range("neck circumference", perimeter(wide, deep), 36.0, 44.3);
  }
  CHECK(checked >= 8);
  CHECK(pelvis_pieces == 2);
  in_range("buttock depth", pelvis_front - pelvis_back, 20.4, 29.1);
  // The stature itself: within ANSUR's p5 (women) to p95 (men) once converted to centimetres for
  // the clips whose units are known (boxing: centimetres; the salsa pair: metres).
  if (name == "boxing_toes.bvh") CHECK((h >= 152.5 && h <= 187.0));
  if (name == "cmu_60_10_salsa_lead_scaled.bvh") CHECK((h >= 1.0 && h <= 1.87));
}

TEST_CASE("a skeleton without the human parts gets the segment rig and says so", "[anim][body]") {
  Character c;
  c.path = "robot";
  for (int k = 0; k < 5; ++k) {
    Joint j;
    j.name = "Link" + std::to_string(k);
    j.parent = k - 1;
    j.rest.translation = Eigen::Vector3d(0, k == 0 ? 0 : 10, 0);
    c.skeleton.joints.push_back(j);
  }
  c.is_bone.assign(5, 1);
  c.is_end_site.assign(5, 0);
  const BodyModel model = build_body_model(c);
  CHECK_FALSE(model.human.human);
  CHECK(model.human.parts_found == 0);
  CHECK_FALSE(model.rig.body_model);
  REQUIRE(model.rig.warnings.size() == 1);
  CHECK(model.rig.warnings[0].find("not a human skeleton") != std::string::npos);
  CHECK(model.rig.ellipsoids.size() == build_segment_rig(c).ellipsoids.size());
  CHECK(build_rig(c, RigKind::Auto).warnings.size() == 1);
}

TEST_CASE("measurement overrides change the model's girths, not its lengths", "[anim][body]") {
  const Character c = synthetic_human();
  BodyMeasurements m;
  m.girth_scale = 0.9;
  m.part_girth_scale = {{"thigh", 1.2}};
  m.bone_girth_scale = {{"Head", 0.5}};
  const Rig base = build_body_model(c).rig, scaled = build_body_model(c, m).rig;
  for (size_t i = 0; i < base.ellipsoids.size(); ++i) {
    const RigEllipsoid &p = base.ellipsoids[i], &q = scaled.ellipsoids[i];
    const double k = 0.9 * (p.part == BodyPart::Thigh ? 1.2 : 1.0) * (p.name == "Head" ? 0.5 : 1.0);
    CAPTURE(p.name);
    CHECK_THAT(q.radii.x(), Catch::Matchers::WithinRel(p.radii.x(), 1e-12));
    CHECK_THAT(q.radii.y(), Catch::Matchers::WithinRel(k * p.radii.y(), 1e-12));
  }
  m = {};
  m.height = 2 * build_body_model(c).height;
  CHECK_THAT(build_body_model(c, m).rig.ellipsoids[index_of_part(base, BodyPart::Head)].radii.y(),
             Catch::Matchers::WithinRel(
                 2 * base.ellipsoids[index_of_part(base, BodyPart::Head)].radii.y(), 1e-12));
}

TEST_CASE("each pair rule on a synthetic human", "[anim][pairs]") {
  const Character c = synthetic_human();
  const Rig rig = build_body_model(c).rig;
  const PairPolicy policy = pair_policy(c, rig);
  auto rule = [&](int a, int b) { return policy.rule(a, b); };
  auto named = [&](const std::string& a, const std::string& b) {
    return rule(index_of(rig, a), index_of(rig, b));
  };
  const int pelvis = index_of_part(rig, BodyPart::Pelvis);
  const int abdomen = index_of_part(rig, BodyPart::Spine);
  const int thorax = index_of_part(rig, BodyPart::Chest);
  CHECK(named("LeftForeArm", "LeftForeArm#1") == PairRule::SameBone);
  CHECK(named("LeftArm", "LeftForeArm") == PairRule::ParentChild);
  CHECK(named("LeftHand", "LeftHandThumb1") == PairRule::ParentChild);
  CHECK(named("LeftHandIndex1", "LeftHandThumb1") == PairRule::Siblings);
  CHECK(rule(pelvis, index_of(rig, "LeftUpLeg")) == PairRule::ParentChild);
  CHECK(rule(abdomen, index_of(rig, "LeftUpLeg")) == PairRule::JointNeighbourhood);
  CHECK(rule(thorax, index_of(rig, "LeftArm")) == PairRule::JointNeighbourhood);
  CHECK(named("Neck", "LeftShoulder") == PairRule::JointNeighbourhood);
  CHECK(named("LeftForeArm", "LeftHandIndex1") == PairRule::JointNeighbourhood);
  // What a body can get wrong is checked.
  CHECK(named("LeftUpLeg", "RightUpLeg") == PairRule::Checked);
  CHECK(rule(thorax, index_of(rig, "LeftHand")) == PairRule::Checked);
  CHECK(rule(pelvis, index_of(rig, "LeftHand")) == PairRule::Checked);
  CHECK(named("LeftForeArm", "LeftUpLeg") == PairRule::Checked);
  CHECK(named("LeftHand", "RightHand") == PairRule::Checked);
  CHECK(named("Head", "LeftHand") == PairRule::Checked);
  CHECK(named("LeftLeg", "RightLeg") == PairRule::Checked);
  CHECK(rule(thorax, index_of(rig, "LeftUpLeg")) == PairRule::Checked);
  CHECK(std::string(to_string(PairRule::JointNeighbourhood)) == "joint neighbourhood");
  // Symmetric.
  for (int i = 0; i < policy.size; ++i) {
    for (int j = 0; j < policy.size; ++j) CHECK(policy.rule(i, j) == policy.rule(j, i));
  }
}

TEST_CASE("each pair rule on the CMU skeleton's segment rig and body model",
          "[anim][pairs][data]") {
  const Character c =
      import_character(ovoid::test::shared_data("cmu_131_01_mj_start_walk_stop.bvh"));
  const Rig segments = build_segment_rig(c);
  const PairPolicy s = pair_policy(c, segments);
  auto seg = [&](const std::string& a, const std::string& b) {
    return s.rule(index_of(segments, a), index_of(segments, b));
  };
  // The noise: fingers and thumb of one hand, the two hip joints, pelvis vs thigh.
  CHECK(seg("LFingers", "LThumb") == PairRule::Siblings);
  CHECK(seg("LHipJoint", "RHipJoint") == PairRule::Siblings);
  CHECK(seg("Hips", "LeftHip") == PairRule::JointNeighbourhood);
  CHECK(seg("LeftCollar", "RightCollar") == PairRule::Siblings);
  CHECK(seg("LeftHip", "RightHip") == PairRule::Checked);
  CHECK(seg("Hips", "LFingers") == PairRule::Checked);
  CHECK(seg("Head", "RightWrist") == PairRule::Checked);

  const Rig body = build_body_model(c).rig;
  REQUIRE(body.body_model);
  const PairPolicy b = pair_policy(c, body);
  auto bod = [&](const std::string& x, const std::string& y) {
    return b.rule(index_of(body, x), index_of(body, y));
  };
  CHECK(bod("LFingers", "LThumb") == PairRule::Siblings);
  CHECK(bod("Hips", "LeftHip") == PairRule::ParentChild);
  CHECK(bod("LeftHip", "RightHip") == PairRule::Checked);
  CHECK(bod("Hips", "LFingers") == PairRule::Checked);
  CHECK(bod("Chest", "LeftShoulder") == PairRule::JointNeighbourhood);
  CHECK(bod("LeftElbow", "LeftElbow#1") == PairRule::SameBone);
}

TEST_CASE("glob patterns match whole names", "[anim][pairs]") {
  CHECK(matches("*Hand*", "LeftHand"));
  CHECK(matches("*Hand*", "lead/RightHandThumb1"));
  CHECK_FALSE(matches("*Hand*", "LeftArm"));
  CHECK(matches("lead/*", "lead/Hips"));
  CHECK_FALSE(matches("lead/*", "follow/Hips"));
  CHECK_FALSE(matches("lead/*", "lead"));
  CHECK(matches("?eft*", "LeftFoot"));
  CHECK_FALSE(matches("?eft*", "eft"));
  CHECK(matches("a*b*c", "aXbYbZc"));
  CHECK_FALSE(matches("a*b*c", "aXbYbZ"));
  CHECK(matches("", ""));
  CHECK_FALSE(matches("", "a"));
  CHECK(matches("*", ""));
  CHECK(matches("LeftHand", "LeftHand"));
  CHECK_FALSE(matches("LeftHand", "LeftHand#1"));
  CHECK(pair_matches({"*Hand*", "*UpLeg"}, "LeftUpLeg", "RightHand"));
  CHECK_FALSE(pair_matches({"*Hand*", "*UpLeg"}, "LeftUpLeg", "RightFoot"));
  CHECK(pair_matches({"lead/*", ""}, "follow/Hips", "lead/Head"));
  CHECK(is_pattern("*Hand"));
  CHECK_FALSE(is_pattern("LeftHand"));
}

TEST_CASE("the scene's body measurements and pair patterns", "[anim][scene][data]") {
  const std::string clip = ovoid::test::shared_data("cmu_131_01_mj_start_walk_stop.bvh");
  const std::string dir = OVOID_TEST_TMP;
  std::filesystem::create_directories(dir);
  auto load = [&](const std::string& character, const std::string& rest) {
    const std::string path = dir + "/body_scene.json";
    std::ofstream(path) << "{\"version\": 1, \"characters\": [{\"name\": \"lead\", \"clip\": \""
                        << clip << "\"" << character << "}]" << rest << "}";
    return load_scene(path);
  };
  const Scene plain = load("", "");
  REQUIRE(plain.characters[0].rig.body_model);  // auto: a human BVH gets the body model
  const Scene thin = load(", \"rig\": \"body\", \"body\": {\"girth_scale\": 0.5}", "");
  REQUIRE(thin.characters[0].rig.ellipsoids.size() == plain.characters[0].rig.ellipsoids.size());
  for (size_t i = 0; i < thin.characters[0].rig.ellipsoids.size(); ++i) {
    CHECK_THAT(
        thin.characters[0].rig.ellipsoids[i].radii.z(),
        Catch::Matchers::WithinRel(0.5 * plain.characters[0].rig.ellipsoids[i].radii.z(), 1e-12));
  }
  CHECK(load(", \"rig\": \"segments\"", "").characters[0].rig.body_model == false);
  const Scene hands = load("", ", \"ignore\": [\"*Wrist*\", [\"Head\", \"?Fingers\"]]");
  for (const auto& pair : hands.ignore) {
    CAPTURE(pair[0], pair[1]);
    const bool wrist = matches("*Wrist*", pair[0]) || matches("*Wrist*", pair[1]);
    CHECK((wrist || pair[0] == "Head" || pair[1] == "Head"));
  }
  CHECK(hands.ignore.size() > 20);
  const Scene only = load("", ", \"check\": [[\"*Wrist\", \"Hips\"]]");
  const size_t n = only.characters[0].rig.ellipsoids.size();
  CHECK(only.ignore.size() == n * (n - 1) / 2 - 2);  // LeftWrist–Hips and RightWrist–Hips left
  CHECK_THROWS_WITH(load("", ", \"ignore\": [\"*Tail*\"]"),
                    Catch::Matchers::Contains("'ignore[0]': no ellipsoid matches '*Tail*'"));
  CHECK_THROWS_WITH(load(", \"body\": {\"height\": -1}", ""),
                    Catch::Matchers::Contains("characters[0].body.height"));
}

namespace {

/// The joints' world similarities in `pose`.
std::vector<Similarity> world_of(const Skeleton& skeleton, const Pose& pose) {
  std::vector<Similarity> w;
  forward_kinematics_similarity(skeleton, pose, Similarity{}, w);
  return w;
}

/// The rig's ellipsoids in `pose`.
std::vector<ovoid::Ellipsoid> posed_of(const Skeleton& skeleton, const Rig& rig, const Pose& pose) {
  const std::vector<Similarity> w = world_of(skeleton, pose);
  std::vector<ovoid::Ellipsoid> out;
  for (const RigEllipsoid& e : rig.ellipsoids) out.push_back(world_ellipsoid(w[e.joint], e));
  return out;
}

struct Injected {
  int injected = 0, caught = 0;
};

/// The injection loop of the IK tests below: for the 20 frames from each of a quarter, half and
/// three quarters of `clip`, the sampled pose changed by `inject`; CHECKs in every such frame that
/// some pair (i, j) of the model's ellipsoids with in_a(i) and in_b(j), checked by pair_policy and
/// not colliding in the rest pose, collides deeper than the contact tolerance (1 cm on 1.75 m of
/// stature). Returns how many frames were injected and caught.
Injected check_injected_frames(const Character& c, const Clip& clip, const BodyModel& model,
                               const std::function<void(Pose&)>& inject,
                               const std::function<bool(int)>& in_a,
                               const std::function<bool(int)>& in_b) {
  const Rig& rig = model.rig;
  const double tolerance = 0.01 / 1.75 * model.height;
  const int n = static_cast<int>(rig.ellipsoids.size());
  const PairPolicy policy = pair_policy(c, rig);
  const std::vector<ovoid::Ellipsoid> rest = posed_of(c.skeleton, rig, rest_pose(c.skeleton));
  Injected out;
  const int frames = clip.frame_count();
  for (int start : {frames / 4, frames / 2, 3 * frames / 4}) {
    for (int k = start; k < start + 20 && k < frames; ++k) {
      Pose pose;
      sample_into(c.skeleton, clip, clip.start + k / clip.fps, pose);
      inject(pose);
      const std::vector<ovoid::Ellipsoid> e = posed_of(c.skeleton, rig, pose);
      ++out.injected;
      bool found = false;
      for (int i = 0; i < n && !found; ++i) {
        for (int j = 0; j < n && !found; ++j) {
          if (!(in_a(i) && in_b(j)) || policy.rule(i, j) != PairRule::Checked) continue;
          if (ovoid::collides(ovoid::classify(rest[i], rest[j]).relation)) continue;
          found = ovoid::collides(ovoid::classify(e[i], e[j]).relation) &&
                  ovoid::contact(e[i], e[j]).depth > tolerance;
        }
      }
      CAPTURE(k);
      CHECK(found);
      out.caught += found;
    }
  }
  return out;
}

}  // namespace

TEST_CASE(
    "a wrist driven into the torso by IK is a collision of that arm with the torso in every "
    "injected frame",
    "[anim][body][pairs][data]") {
  // Premise: two-bone IK (tests/support/arm_ik.h) puts the left wrist joint at the thorax
  // ellipsoid's centre, so the hand's and the distal forearm's ellipsoids lie half inside the
  // thorax: far deeper than the contact tolerance (1 cm on 1.75 m of stature) whatever else the
  // clip does. Every such frame must have a checked pair (pair_policy, and not overlapping in the
  // rest pose) of a left-arm ellipsoid and a torso ellipsoid deeper than the tolerance.
  struct Arm {
    const char* clip;
    const char* shoulder;
    const char* elbow;
    const char* wrist;
  };
  const Arm arm =
      GENERATE(Arm{"cmu_131_01_mj_start_walk_stop.bvh", "LeftShoulder", "LeftElbow", "LeftWrist"},
               Arm{"cmu_131_02_mj_start_walk_stop.bvh", "LeftShoulder", "LeftElbow", "LeftWrist"},
               Arm{"cmu_01_01_forward_jumps.bvh", "LeftArm", "LeftForeArm", "LeftHand"},
               Arm{"cmu_60_10_salsa_lead_scaled.bvh", "lShldr", "lForeArm", "lHand"},
               Arm{"cmu_61_10_salsa_follow_scaled.bvh", "lShldr", "lForeArm", "lHand"},
               Arm{"boxing_toes.bvh", "LeftShoulder", "LeftElbow", "LeftWrist"});
  CAPTURE(arm.clip);
  const Character c = import_character(ovoid::test::shared_data(arm.clip));
  const Clip clip = select_clip(c, "");
  const BodyModel model = build_body_model(c);
  REQUIRE(model.rig.body_model);
  const Rig& rig = model.rig;
  const int shoulder = *c.skeleton.find_joint(arm.shoulder);
  const int elbow = *c.skeleton.find_joint(arm.elbow);
  const int wrist = *c.skeleton.find_joint(arm.wrist);
  const int thorax = index_of_part(rig, BodyPart::Chest);
  auto torso = [&](int i) {
    const BodyPart p = rig.ellipsoids[i].part;
    return p == BodyPart::Chest || p == BodyPart::Spine || p == BodyPart::Pelvis;
  };
  auto left_arm = [&](int i) { return c.skeleton.is_ancestor(elbow, rig.ellipsoids[i].joint); };
  const Injected r = check_injected_frames(
      c, clip, model,
      [&](Pose& pose) {
        ovoid::test::reach(c.skeleton, pose, shoulder, elbow, wrist,
                           posed_of(c.skeleton, rig, pose)[thorax].center());
      },
      left_arm, torso);
  std::cout << arm.clip << ": " << r.caught << " of " << r.injected << " injected frames caught\n";
  CHECK(r.injected == 60);
}

TEST_CASE("check's pair filter skips what the pair rules skip, with their reasons",
          "[anim][pairs][data]") {
  const Scene scene =
      scene_from_clip(ovoid::test::shared_data("cmu_131_01_mj_start_walk_stop.bvh"));
  REQUIRE(scene.characters[0].rig.body_model);
  const PairFilter filter = scene_pair_filter(scene);
  const Rig& rig = scene.characters[0].rig;
  auto reason = [&](const std::string& a, const std::string& b) {
    return std::string(to_string(filter.reason(index_of(rig, a), index_of(rig, b))));
  };
  CHECK(reason("LFingers", "LThumb") == "siblings at one joint");
  CHECK(reason("Chest", "LeftShoulder") == "joint neighbourhood");
  CHECK(reason("Hips", "LeftHip") == "parent-child");
  CHECK(reason("LeftElbow", "LeftElbow#1") == "same bone");
  CHECK(reason("Hips", "LFingers").empty());
  CHECK(reason("LeftHip", "RightHip").empty());
  CHECK(reason("Head", "RightWrist").empty());
}

TEST_CASE(
    "a knee driven into the other knee is a collision of the two legs in every injected "
    "frame",
    "[anim][body][pairs][data]") {
  // Premise: aiming the left thigh at the right knee (tests/support/arm_ik.h) puts the left knee
  // joint on the right knee joint: both knees' ellipsoids (distal thigh, proximal shank, radii
  // about .04 H) then overlap by about their diameters, far beyond the 1 cm-on-1.75 m tolerance.
  struct Leg {
    const char* clip;
    const char* hip;
    const char* knee;
    const char* other_knee;
  };
  const Leg leg =
      GENERATE(Leg{"cmu_131_01_mj_start_walk_stop.bvh", "LeftHip", "LeftKnee", "RightKnee"},
               Leg{"cmu_01_01_forward_jumps.bvh", "LeftUpLeg", "LeftLeg", "RightLeg"},
               Leg{"cmu_60_10_salsa_lead_scaled.bvh", "lThigh", "lShin", "rShin"},
               Leg{"boxing_toes.bvh", "LeftHip", "LeftKnee", "RightKnee"});
  CAPTURE(leg.clip);
  const Character c = import_character(ovoid::test::shared_data(leg.clip));
  const Clip clip = select_clip(c, "");
  const BodyModel model = build_body_model(c);
  const Rig& rig = model.rig;
  const int hip = *c.skeleton.find_joint(leg.hip), knee = *c.skeleton.find_joint(leg.knee);
  const int other = *c.skeleton.find_joint(leg.other_knee);
  const int other_hip = c.skeleton.joints[other].parent;
  auto on = [&](int root, int i) { return c.skeleton.is_ancestor(root, rig.ellipsoids[i].joint); };
  const Injected r = check_injected_frames(
      c, clip, model,
      [&](Pose& pose) {
        ovoid::test::aim(c.skeleton, pose, hip, knee,
                         world_of(c.skeleton, pose)[other].translation);
      },
      [&](int i) { return on(hip, i); }, [&](int i) { return on(other_hip, i); });
  std::cout << leg.clip << ": " << r.caught << " of " << r.injected
            << " injected knee frames caught\n";
}
