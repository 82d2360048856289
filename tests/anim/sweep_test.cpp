// The sweep between frames (anim/sweep.h) against closed-form and independent answers.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "anim/check.h"
#include "anim/motion_bound.h"
#include "anim/sweep.h"
#include "core/classify.h"
#include "tests/support/moved_point.h"
#include "tests/support/scene_builder.h"
#include "tests/support/two_bone_arm.h"

namespace {

using namespace ovoid;
using namespace ovoid::anim;

Ellipsoid sphere(const Eigen::Vector3d& c, double r) {
  return Ellipsoid(c, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Constant(r));
}

SweepOutcome sweep_all(const PairPose& pose, double t0, double t1, double va, double vb) {
  const std::pair<Ellipsoid, Ellipsoid> p0 = pose(t0), p1 = pose(t1);
  return sweep_pair(pose, t0, t1, contact_evidence(p0.first, p0.second),
                    contact_evidence(p1.first, p1.second), va, vb);
}

/// The instants in [t0, t1] where `meets(t)` changes, by bisection of the exact test on a grid
/// of `steps` (an oracle independent of the sweep's certificates; a change between two grid
/// points is assumed single, which the cases below satisfy by construction).
std::vector<double> crossings(const std::function<bool(double)>& meets, double t0, double t1,
                              int steps) {
  std::vector<double> out;
  bool previous = meets(t0);
  for (int k = 1; k <= steps; ++k) {
    double lo = t0 + (t1 - t0) * (k - 1) / steps, hi = t0 + (t1 - t0) * k / steps;
    const bool now = meets(hi);
    if (now != previous) {
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (meets(mid) == previous ? lo : hi) = mid;
      }
      out.push_back(0.5 * (lo + hi));
    }
    previous = now;
  }
  return out;
}

}  // namespace

TEST_CASE("two spheres translating meet at the closed-form times", "[anim][sweep]") {
  // A (radius 1) moves along x at speed v from x = -5; B (radius 1) sits at (0, h, 0). They meet
  // while (v t - 5)² + h² <= 4: t = (5 ∓ √(4 - h²)) / v.
  const double v = GENERATE(1.0, 3.0, 40.0);
  const double h = GENERATE(0.0, 1.0, 1.9);
  CAPTURE(v, h);
  const PairPose pose = [&](double t) {
    return std::make_pair(sphere({v * t - 5, 0, 0}, 1), sphere({0, h, 0}, 1));
  };
  const SweepOutcome out = sweep_all(pose, 0, 10 / v, v, 0);
  const double enter = (5 - std::sqrt(4 - h * h)) / v, leave = (5 + std::sqrt(4 - h * h)) / v;
  REQUIRE(out.meeting.size() == 1);
  CHECK(out.undecided.empty());
  // Conservative: the reported interval holds the true one, within the tolerance.
  CHECK(out.meeting[0].first <= enter);
  CHECK(out.meeting[0].first >= enter - kSweepTimeTolerance);
  CHECK(out.meeting[0].second >= leave);
  CHECK(out.meeting[0].second <= leave + kSweepTimeTolerance);
  CHECK(out.deepest_time == Approx(5 / v).margin(0.05 / v));
}

TEST_CASE("a contact entered within an interval reports its deepest instant, also inside it",
          "[anim][sweep]") {
  // Sphere A (radius 1) at x(t), B (radius 1) at the origin; they touch where x = 2. The pair is
  // apart at t = 0 and overlaps at t = 1: the interval is swept from t = 0 only.
  SECTION("deepening towards the overlapping end: the end is the deepest") {
    // x = 3 - 1.5 t: depth 2 - x grows to 0.5 at t = 1; contact from t = 2/3.
    const PairPose pose = [](double t) {
      return std::make_pair(sphere({3 - 1.5 * t, 0, 0}, 1), sphere({0, 0, 0}, 1));
    };
    const SweepOutcome out = sweep_all(pose, 0, 1, 1.5, 0);
    REQUIRE(out.meeting.size() == 1);
    CHECK(out.meeting[0].first <= 2.0 / 3);
    CHECK(out.meeting[0].first >= 2.0 / 3 - kSweepTimeTolerance);
    CHECK(out.meeting[0].second == 1);
    CHECK(out.deepest_time == 1);
    CHECK(out.deepest.scale == Approx(0.75));  // s = |x| / 2 for two unit spheres
  }
  SECTION("deepest inside the interval: found there, not at the sampled end") {
    // x = 3 - 9 t + 7.5 t²: contact from t = (9 - √51) / 15, deepest at t = 0.6 (x = 0.3, depth
    // 1.7), x = 1.5 at t = 1 (depth 0.5); |dx/dt| <= 9.
    const PairPose pose = [](double t) {
      return std::make_pair(sphere({3 - 9 * t + 7.5 * t * t, 0, 0}, 1), sphere({0, 0, 0}, 1));
    };
    const SweepOutcome out = sweep_all(pose, 0, 1, 9, 0);
    REQUIRE(out.meeting.size() == 1);
    const double enter = (9 - std::sqrt(51.0)) / 15;
    CHECK(out.meeting[0].first <= enter);
    CHECK(out.meeting[0].first >= enter - kSweepTimeTolerance);
    CHECK(out.deepest_time == Approx(0.6).margin(0.03));
    CHECK(out.deepest.scale < 0.2);  // s(0.6) = 0.15; s(1) = 0.75
  }
}

TEST_CASE("two spheres passing apart are proved separated, a graze gives a tolerance-wide touch",
          "[anim][sweep]") {
  SECTION("miss by 0.01") {
    const PairPose pose = [](double t) {
      return std::make_pair(sphere({t - 5, 0, 0}, 1), sphere({0, 2.01, 0}, 1));
    };
    const SweepOutcome out = sweep_all(pose, 0, 10, 1, 0);
    CHECK(out.meeting.empty());
    CHECK(out.undecided.empty());
    CHECK(out.evaluations < 60);
  }
  SECTION("exact graze at t = 5") {
    // The gap (t - 5)² / 4 + O((t - 5)⁴) vanishes only at t = 5, to second order: no certificate
    // separates the pair near it, and the sweep reports meeting there — each reported instant
    // within the tolerance of one where the pair is closer than (V_A + V_B) times the tolerance.
    const PairPose pose = [](double t) {
      return std::make_pair(sphere({t - 5, 0, 0}, 1), sphere({0, 2, 0}, 1));
    };
    // Near a second-order graze the certificates shrink quadratically, so the budget may end
    // first: t = 5 is then undecided, never separated.
    const SweepOutcome out = sweep_all(pose, 0, 10, 1, 0);
    bool holds_five = false;
    for (const auto* list : {&out.meeting, &out.undecided}) {
      for (const auto& m : *list) holds_five = holds_five || (m.first <= 5 && m.second >= 5);
    }
    CHECK(holds_five);
    for (const auto& m : out.meeting) {
      CAPTURE(m.first, m.second);
      const double middle = 0.5 * (m.first + m.second);
      CHECK(m.second - m.first <= kSweepTimeTolerance);
      CHECK(std::hypot(middle - 5, 2.0) - 2 <= 1 * kSweepTimeTolerance);
    }
  }
}

TEST_CASE("a sphere orbiting through an ellipsoid meets it where the exact test says",
          "[anim][sweep]") {
  // A sphere of radius 0.5 on a circle of radius 3 about the origin (1 rad/s) through the
  // ellipsoid of semi-axes (4, 1, 1.5) turned by 0.3 rad about z: its points move at most
  // 1 · (3 + 0.5) per second. The oracle: classify (certified) bisected on a fine grid.
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const Ellipsoid fixed(Eigen::Vector3d::Zero(), turn, Eigen::Vector3d(4, 1, 1.5));
  const double z = GENERATE(0.0, 1.2);
  CAPTURE(z);
  const PairPose pose = [&](double t) {
    return std::make_pair(sphere({3 * std::cos(t), 3 * std::sin(t), z}, 0.5), fixed);
  };
  // From a quarter turn (outside, above the ellipsoid's short axis) once round: both ends apart,
  // so that every contact's start and end is located (sweep.h).
  const double t0 = M_PI / 2, t1 = t0 + 2 * M_PI;
  REQUIRE(classify(pose(t0).first, fixed).relation == Relation::Separated);
  const SweepOutcome out = sweep_all(pose, t0, t1, 3.5, 0);
  const std::vector<double> cross = crossings(
      [&](double t) {
        const std::pair<Ellipsoid, Ellipsoid> p = pose(t);
        return classify(p.first, p.second).relation != Relation::Separated;
      },
      t0, t1, 2000);
  std::vector<std::pair<double, double>> expected;
  double open = -1.0;
  for (double c : cross) {
    if (open < 0) {
      open = c;
    } else {
      expected.push_back({open, c});
      open = -1;
    }
  }
  if (open >= 0) expected.push_back({open, t1});
  REQUIRE(expected.size() >= 2);  // premise: it passes through both arms
  REQUIRE(out.meeting.size() == expected.size());
  CHECK(out.undecided.empty());
  for (size_t i = 0; i < expected.size(); ++i) {
    CAPTURE(i, expected[i].first, expected[i].second);
    CHECK(out.meeting[i].first <= expected[i].first + 1e-9);
    CHECK(out.meeting[i].first >= expected[i].first - kSweepTimeTolerance - 1e-9);
    CHECK(out.meeting[i].second >= expected[i].second - 1e-9);
    CHECK(out.meeting[i].second <= expected[i].second + kSweepTimeTolerance + 1e-9);
  }
}

namespace {

// The two-bone arm of check_test.cpp (tests/support/two_bone_arm.h) with two keys only: the
// shoulder turns the arm inward by φ (Rz(-φ)) and the elbow back (Rz(+φ)), so that the forearm
// ellipsoid, the torso's (3, 6, 2) scaled by k = 1/4, has centre c(φ) = (4 - 3 sin φ, 3.5 - 3 cos
// φ, 0) and meets the torso iff |D⁻¹ c(φ)| <= 1 + k. Keys φ = 0 at t = 0 and φ = 170° at t = 1 (1
// fps): both clear, and slerp turns each joint at constant speed, φ(t) = 170° t, through poses
// inside the torso.
constexpr double kKeyAngle = 170.0 * M_PI / 180.0;

double arm_gap(double phi) {
  const double x = 4 - 3 * std::sin(phi), y = 3.5 - 3 * std::cos(phi);
  return (x / 3) * (x / 3) + (y / 6) * (y / 6) - 1.25 * 1.25;
}

Scene two_key_arm() {
  return ovoid::test::two_bone_arm(1, 1, {{0, 0}, {1, kKeyAngle}}, 0.25);
}

/// The root of arm_gap on [lo, hi] (its sign changes there), by bisection.
double arm_root(double lo, double hi) {
  const bool low_sign = arm_gap(lo) < 0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((arm_gap(mid) < 0) == low_sign ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("a two-key arm whose slerp passes through the torso is found between the frames",
          "[anim][sweep]") {
  REQUIRE(arm_gap(0) > 0);              // premise: the first key is clear
  REQUIRE(arm_gap(kKeyAngle) > 0);      // and the second
  REQUIRE(arm_gap(kKeyAngle / 2) < 0);  // and the half-way pose is inside the torso
  const double enter = arm_root(0, kKeyAngle / 2) / kKeyAngle;
  const double leave = arm_root(kKeyAngle / 2, kKeyAngle) / kKeyAngle;
  const Scene scene = two_key_arm();

  CheckOptions discrete;
  discrete.discrete = true;
  const CheckResult d = check_scene(scene, discrete);
  CHECK(d.collisions.empty());  // the sampled check sees nothing
  CHECK(d.contacts.empty());
  CHECK_FALSE(d.continuous);

  const CheckResult c = check_scene(scene, {});
  REQUIRE(c.continuous);
  REQUIRE(c.collisions.size() == 1);
  const PairSummary& p = c.collisions[0];
  CHECK(c.names[p.a] == "ForeArm");
  CHECK(c.names[p.b] == "Torso");
  CHECK(p.intervals.empty());  // between frames only
  CHECK(p.deepest_frame == -1);
  REQUIRE(p.times.size() == 1);
  CHECK(p.times[0].first <= enter);
  CHECK(p.times[0].first >= enter - kSweepTimeTolerance);
  CHECK(p.times[0].second >= leave);
  CHECK(p.times[0].second <= leave + kSweepTimeTolerance);
  CHECK(p.deepest_time > enter);
  CHECK(p.deepest_time < leave);
  CHECK(p.min_scale < 1);
  CHECK(c.undecided.empty());
  // The deepest instant's contact is the pair's in report order, ForeArm (a) then Torso (b),
  // though the torso comes first in the scene: Perram–Wertheim's, from a towards b.
  const double phi = kKeyAngle * p.deepest_time;
  const Ellipsoid fore(Eigen::Vector3d(4 - 3 * std::sin(phi), 3.5 - 3 * std::cos(phi), 0),
                       Eigen::Quaterniond::Identity(), 0.25 * Eigen::Vector3d(3, 6, 2));
  const Ellipsoid torso(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), {3, 6, 2});
  const Contact expected = contact(fore, torso);
  CHECK(p.min_scale == Approx(expected.scale).epsilon(1e-9));
  CHECK(p.normal.dot(expected.normal) > 1 - 1e-9);
  CHECK((p.point - expected.point).norm() < 1e-9);
}

TEST_CASE("the motion bound exceeds every displacement of the ellipsoids' points",
          "[anim][sweep]") {
  // Premise: a point of an ellipsoid moves at most V dt over dt (motion_bound.h). Checked on the
  // two-key arm by the displacement of the centre and the axis tips between fine time steps.
  const Scene scene = two_key_arm();
  const std::vector<SceneEllipsoid> ellipsoids = scene_ellipsoids(scene);
  const MotionBound bound(scene, ellipsoids);
  SweepStage stage(
      scene, ellipsoids, [](int, int) { return true; }, 1, 0);
  std::vector<double> v;
  bound.speeds(0, 1, v);
  const double dt = 1e-3;
  double tightest = 0;  // the largest ratio of displacement to bound seen
  for (int k = 0; k < 1000; ++k) {
    const std::vector<Ellipsoid> p = stage.pose_all(k * dt), q = stage.pose_all((k + 1) * dt);
    for (size_t i = 0; i < p.size(); ++i) {
      for (int axis = -1; axis < 3; ++axis) {
        const double moved = ovoid::test::moved_point(p[i], q[i], axis);
        CHECK(moved <= v[i] * dt);
        if (v[i] > 0) tightest = std::max(tightest, moved / (v[i] * dt));
      }
    }
  }
  CHECK(tightest > 0.3);  // the bound is not vacuous: within a factor of about 3 of the motion
}

TEST_CASE("the sweep takes each pair in the given order: its deepest contact is a's towards b",
          "[anim][sweep]") {
  // The report lists a pair a before b by name and its contact from a towards b; the sweep's
  // deepest instant goes into that entry, so the stage must solve it in that order, whatever the
  // scene order (here the torso comes before the forearm).
  const Scene scene = two_key_arm();
  const std::vector<SceneEllipsoid> ellipsoids = scene_ellipsoids(scene);
  auto index_of = [&](const std::string& name) {
    for (size_t i = 0; i < ellipsoids.size(); ++i)
      if (scene.characters[0].rig.ellipsoids[ellipsoids[i].ellipsoid].name == name)
        return static_cast<int>(i);
    return -1;
  };
  const int torso = index_of("Torso"), fore = index_of("ForeArm");
  REQUIRE(torso >= 0);
  REQUIRE(fore > torso);
  const bool reversed = GENERATE(false, true);
  CAPTURE(reversed);
  std::vector<int> rank(ellipsoids.size());
  for (size_t i = 0; i < rank.size(); ++i)
    rank[i] = reversed ? static_cast<int>(rank.size() - 1 - i) : static_cast<int>(i);
  SweepStage stage(
      scene, ellipsoids,
      [&](int i, int j) { return std::min(i, j) == torso && std::max(i, j) == fore; }, 1, 0, rank);
  const std::vector<Ellipsoid> w1 = stage.pose_all(1);
  stage.interval(1, stage.pose_all(0), w1);
  REQUIRE(stage.pairs().size() == 1);
  const SweptPair& p = stage.pairs()[0];
  CHECK(p.a == (reversed ? fore : torso));
  CHECK(p.b == (reversed ? torso : fore));
  REQUIRE(p.has_deepest);
  const Contact expected =
      contact(stage.pose_one(p.a, p.deepest_time), stage.pose_one(p.b, p.deepest_time));
  CHECK(p.deepest.scale == Approx(expected.scale).epsilon(1e-12));
  CHECK(p.deepest.normal.dot(expected.normal) > 1 - 1e-12);
  CHECK((p.deepest.point - expected.point).norm() < 1e-9);
  // The contact solved at the frame (t = 1), offered to the narrow phase, is that frame's, in
  // that order only.
  const Contact* at_frame = stage.frame_contact(1, p.a, p.b);
  REQUIRE(at_frame != nullptr);
  const Contact direct = contact(w1[p.a], w1[p.b]);
  CHECK(at_frame->scale == direct.scale);
  CHECK(at_frame->normal == direct.normal);
  CHECK(at_frame->point == direct.point);
  CHECK(stage.frame_contact(1, p.b, p.a) == nullptr);
  CHECK(stage.frame_contact(2, p.a, p.b) == nullptr);
}

TEST_CASE("a long ellipsoid spinning into another is met where the exact test says",
          "[anim][sweep]") {
  // The second-order certificate with a spinning ellipsoid. A Block ellipsoid on the root, a
  // Mount joint (a small ellipsoid of its own, so that the rod's nearest ellipsoid-carrying
  // ancestor is not the block and the pair is checked) and below it a Rod joint turning about z
  // from 0 to -0.6 rad in one second (one slerp interval), carrying a long thin ellipsoid.
  // Apart at t = 0, overlapping at t = 1: the sweep advances from t = 0 with the rod's exact
  // rates. (Neutral joint names: a torso and an arm by name would be a joint neighbourhood.)
  // - "hanging": the rod hangs 2 below its joint at (4, 5, 0) and swings its tip into the side
  //   of a torso-sized block (radii 3, 6, 2): centre velocity and spin together.
  // - "spinning": the rod (2 long, 0.05 thick) turns about its own centre, its side 0.05 from a
  //   sphere of radius 10: the gap's rate is 0 at t = 0 and it closes only through the spin's
  //   curvature (|q|² / |p| = 28.8 against a point acceleration of about 1): without that term
  //   the certificate at t = 0 would reach past the first contact (about 0.17 s).
  // The oracle: classify (certified) bisected on the exact poses.
  const bool spinning = GENERATE(false, true);
  const double thick = spinning ? 0.05 : GENERATE(0.3, 0.05);
  CAPTURE(spinning, thick);
  const Eigen::Vector3d mount(4, spinning ? 3 : 5, 0), rod_centre(0, spinning ? 0 : -2, 0);
  const Ellipsoid block =
      spinning ? Ellipsoid({-6.1, 3, 0}, Eigen::Quaterniond::Identity(), {10, 10, 10})
               : Ellipsoid({0, 0, 0}, Eigen::Quaterniond::Identity(), {3, 6, 2});
  const double swing = -0.6;
  ovoid::test::CharacterBuilder builder("spin");
  const int base = builder.joint("Base", -1, {0, 0, 0});
  const int mount_joint = builder.joint("Mount", base, mount);
  const int rod_joint = builder.joint("Rod", mount_joint, {0, 0, 0});
  builder.ellipsoid("Block", base, block.center(), block.radii())
      .ellipsoid("Mount", mount_joint, {0, 0, 1}, {0.1, 0.1, 0.1})
      .ellipsoid("Rod", rod_joint, rod_centre, {thick, 2, thick})
      .rotate_z(rod_joint, 2, 1.0, [&](int k) { return swing * k; });
  const Scene scene = ovoid::test::scene_of({builder.build()});
  auto rod = [&](double t) {
    const Eigen::Quaterniond r(Eigen::AngleAxisd(swing * t, Eigen::Vector3d::UnitZ()));
    return Ellipsoid(mount + r * rod_centre, r, Eigen::Vector3d(thick, 2, thick));
  };
  REQUIRE(classify(rod(0), block).relation == Relation::Separated);
  REQUIRE(classify(rod(1), block).relation == Relation::Overlapping);
  const std::vector<double> cross =
      crossings([&](double t) { return classify(rod(t), block).relation != Relation::Separated; },
                0, 1, 1000);
  REQUIRE(cross.size() == 1);
  const CheckResult r = check_scene(scene, {});
  REQUIRE(r.continuous);
  // A collision or a contact, depending on the depth at t = 1 against the tolerance.
  REQUIRE(r.collisions.size() + r.contacts.size() == 1);
  const PairSummary& p = r.collisions.empty() ? r.contacts[0] : r.collisions[0];
  CHECK(r.names[p.b] == "Rod");
  REQUIRE(p.times.size() == 1);
  CAPTURE(cross[0], p.times[0].first, r.sweep.evaluations);
  CHECK(p.times[0].first <= cross[0] + 1e-9);
  CHECK(p.times[0].first >= cross[0] - kSweepTimeTolerance - 1e-9);
  CHECK(p.times[0].second == 1.0);
  CHECK(r.undecided.empty());
}

/// The gap across the plane with unit normal n from a towards b (no rounding margin).
double slab_gap_of(const Ellipsoid& a, const Ellipsoid& b, const Eigen::Vector3d& n) {
  return -b.support(-n) - a.support(n);
}

TEST_CASE("the slab across the Perram-Wertheim direction at a given lambda", "[anim][sweep]") {
  // Random separated and overlapping pairs of general ellipsoids: at the contact's own λ the
  // warm slab is the contact's (its normal and gap), at any λ a positive gap is a true separation
  // (the exact test), and an overlapping pair never gets one.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), radius(0.2, 1.5);
  int separated = 0, overlapping = 0, slabs = 0;
  for (int k = 0; k < 400; ++k) {
    auto random_ellipsoid = [&](const Eigen::Vector3d& c) {
      const Eigen::Quaterniond q =
          Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized();
      return Ellipsoid(c, q, Eigen::Vector3d(radius(rng), radius(rng), radius(rng)));
    };
    const Ellipsoid a = random_ellipsoid(Eigen::Vector3d::Zero());
    const double spread = k % 2 ? 1.2 : 4.0;  // half of them close
    const Ellipsoid b = random_ellipsoid(spread * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    const SweepEvidence solved = contact_evidence(a, b);
    const Relation exact = classify(a, b).relation;
    if (solved.contact.scale > 1.001) {
      ++separated;
      const SweepEvidence at = warm_evidence(a, b, solved.contact.lambda);
      REQUIRE(at.state == SweepState::Separated);
      CHECK(at.normal.dot(solved.contact.normal) > 1 - 1e-9);
      CHECK(at.gap >= 0.999 * slab_gap_of(a, b, solved.contact.normal));
      CHECK_FALSE(at.solved);
      CHECK(at.lambda == solved.contact.lambda);
    } else if (solved.contact.scale < 0.999) {
      ++overlapping;
    }
    for (const double lambda : {0.05, 0.3, 0.5, 0.7, 0.95}) {
      const SweepEvidence e = warm_evidence(a, b, lambda);
      if (e.state == SweepState::Separated) {
        ++slabs;
        CHECK(exact == Relation::Separated);
        CHECK(e.gap > 0);
      }
    }
  }
  CHECK(separated > 50);
  CHECK(overlapping > 50);
  CHECK(slabs > 5 * separated / 2);  // most λ give a slab for a separated pair
  CHECK(warm_evidence(sphere({0, 0, 0}, 1), sphere({3, 0, 0}, 1), 0.0).state ==
        SweepState::Unknown);  // λ outside (0, 1): no slab
}

TEST_CASE("a long approach carried interval to interval meets at the closed-form instant",
          "[anim][sweep]") {
  // Two parallel rods (radii 10, 0.5, 0.5, turned 45 degrees about z, so that their boxes meet
  // from the start) on two characters; B moves towards A across their long axes at 1 unit/s, its
  // centre D(t) = 15.05 - t from A's: they touch at D = 1, t = 14.05 s, between the frames of
  // 10 fps. Apart by up to 14 units over ~140 intervals, the sweep carries each gap less the speed
  // bound's motion from interval to interval; carried without that motion it would miss the touch.
  const int frames = 151;
  const double fps = 10;
  const double turn = M_PI / 4;
  const Eigen::Vector3d across(std::cos(turn + M_PI / 2), std::sin(turn + M_PI / 2), 0);
  ovoid::test::CharacterBuilder a("A"), b("B");
  const int ja = a.joint("a", -1, Eigen::Vector3d::Zero());
  a.ellipsoid("rodA", ja, Eigen::Vector3d::Zero(), {10, 0.5, 0.5});
  a.rotate_z(ja, frames, fps, [&](int) { return turn; });
  const int jb = b.joint("b", -1, Eigen::Vector3d::Zero());
  b.ellipsoid("rodB", jb, Eigen::Vector3d::Zero(), {10, 0.5, 0.5});
  b.rotate_z(jb, frames, fps, [&](int) { return turn; });
  b.translate(jb, frames, fps, [&](int k) { return Eigen::Vector3d((15.05 - k / fps) * across); });
  const Scene scene = ovoid::test::scene_of({a.build(), b.build()});
  const CheckResult c = check_scene(scene, {});
  REQUIRE(c.continuous);
  std::vector<PairSummary> met = c.collisions;
  met.insert(met.end(), c.contacts.begin(), c.contacts.end());
  REQUIRE(met.size() == 1);
  const PairSummary& p = met[0];
  REQUIRE(p.times.size() == 1);
  CHECK(p.times[0].first <= 14.05);
  CHECK(p.times[0].first >= 14.05 - kSweepTimeTolerance);
  CHECK(p.times[0].second == Approx((frames - 1) / fps));
  REQUIRE_FALSE(p.intervals.empty());
  CHECK(p.intervals[0].first == 141);  // the first sampled frame that meets (D = 0.95)
  CHECK(c.undecided.empty());
}
