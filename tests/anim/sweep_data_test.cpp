// The sweep against dense sampling on the shared clips: the sampled check at 10x the rate finds
// nothing outside the continuous times, and each continuous interval has, at 1000x the rate
// around it, a sampled meeting frame — or is shorter than one such frame plus the tolerance.
#include <catch2/catch.hpp>
#include <map>
#include <tuple>

#include "anim/check.h"
#include "anim/scene.h"
#include "anim/sweep.h"
#include "tests/support/moved_point.h"
#include "tests/support/shared_data.h"

namespace {

using namespace ovoid::anim;
using ovoid::Ellipsoid;
using Times = std::vector<std::pair<double, double>>;

/// Per pair (names), the union of its times over collisions and contacts.
std::map<std::pair<std::string, std::string>, Times> times_by_pair(const CheckResult& r) {
  std::map<std::pair<std::string, std::string>, Times> out;
  for (const auto* list : {&r.collisions, &r.contacts}) {
    for (const PairSummary& p : *list) {
      Times& t = out[{r.names[p.a], r.names[p.b]}];
      t.insert(t.end(), p.times.begin(), p.times.end());
    }
  }
  return out;
}

/// A shared clip's first scene, its ellipsoids, and a sweep stage over every pair of them at the
/// clip's rate; skips the test (exit 77) when the clip is absent.
struct ClipStage {
  Scene scene;
  std::vector<SceneEllipsoid> ellipsoids;
  double fps;
  SweepStage stage;
  explicit ClipStage(const std::string& name)
      : scene(scenes_from_clip(ovoid::test::shared_data(name), "").at(0)),
        ellipsoids(scene_ellipsoids(scene)),
        fps(scene.characters[0].clip_data.fps),
        stage(
            scene, ellipsoids, [](int, int) { return true; }, fps, 0) {}
};

bool inside(const Times& times, double t, double slack) {
  for (const auto& i : times) {
    if (t >= i.first - slack && t <= i.second + slack) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("continuous times hold every meeting of 10x sampling and are found by 1000x sampling",
          "[anim][sweep][data]") {
  const std::string name = GENERATE(as<std::string>{}, "cmu_01_01_forward_jumps.bvh",
                                    "cmu_131_01_mj_start_walk_stop.bvh", "boxing_toes.bvh");
  CAPTURE(name);
  const Scene scene = scenes_from_clip(ovoid::test::shared_data(name), "").at(0);
  CheckOptions options;
  options.last_frame = 359;  // 3 s at 120 fps: keeps the test short
  const CheckResult c = check_scene(scene, options);
  REQUIRE(c.continuous);
  // Undecided parts are in the times (conservative); few of them.
  CHECK(c.undecided.size() <= 3);
  const auto continuous = times_by_pair(c);

  // 10x: every sampled meeting instant lies inside the pair's continuous times.
  CheckOptions dense = options;
  dense.discrete = true;
  dense.fps = 10 * c.fps;
  dense.last_frame = 10 * options.last_frame;
  const CheckResult d = check_scene(scene, dense);
  int dense_pairs = 0;
  for (const auto& item : times_by_pair(d)) {
    CAPTURE(item.first.first, item.first.second);
    ++dense_pairs;
    const auto found = continuous.find(item.first);
    REQUIRE(found != continuous.end());
    for (const auto& i : item.second) {
      CAPTURE(i.first, i.second);
      CHECK(inside(found->second, i.first, 1e-9));
      CHECK(inside(found->second, i.second, 1e-9));
    }
  }
  // 1000x around each continuous interval that no sampled frame at the clip's rate holds.
  int between = 0, checked = 0;
  // Under the sanitizers (20x slower) the first 4 intervals only; every one in Release.
  const int most = ovoid::test::kSanitizerStride > 1 ? 4 : 1 << 30;
  for (const auto& item : continuous) {
    for (const auto& i : item.second) {
      if (checked++ >= most) break;
      const double rate = 1000 * c.fps;
      CheckOptions fine;
      fine.discrete = true;
      fine.fps = rate;
      fine.first_frame =
          std::max(0, static_cast<int>(std::floor((i.first - c.start_time) * rate)) - 1);
      fine.last_frame = std::min(check_clip_frames(scene, rate) - 1,
                                 static_cast<int>(std::ceil((i.second - c.start_time) * rate)) + 1);
      const CheckResult f = check_scene(scene, fine);
      const auto hits = times_by_pair(f);
      const auto hit = hits.find(item.first);
      CAPTURE(item.first.first, item.first.second, i.first, i.second);
      if (hit == hits.end()) {
        ++between;
        CHECK(i.second - i.first <= 1 / rate + 2 * kSweepTimeTolerance);
      }
    }
  }
  INFO("pairs at 10x: " << dense_pairs << ", continuous intervals unseen at 1000x: " << between);
  CHECK(dense_pairs > 0);  // the clip has contacts: the comparison means something
}

TEST_CASE(
    "the posed motion bound exceeds every displacement on the shared clips, never the chain's",
    "[anim][sweep][data]") {
  // Premise of every certificate: no point of an ellipsoid moves faster than the sweep's bound
  // over an interval (motion_bound.h, the posed lever arms). Measured on every ellipsoid and
  // every interval of 2 s of each clip by the displacement of the centre and the axis tips
  // between 16 steps of each interval.
  const std::string name = GENERATE(as<std::string>{}, "cmu_01_01_forward_jumps.bvh",
                                    "cmu_60_10_salsa_lead_scaled.bvh", "boxing_toes.bvh");
  CAPTURE(name);
  ClipStage clip(name);
  std::vector<double> v, chain;
  double tightest = 0, gain = 0;
  long checked = 0;
  const int steps = ovoid::test::kSanitizerStride > 1 ? 4 : 16;  // 4 under the sanitizers
  for (int k = 1; k <= static_cast<int>(2 * clip.fps); ++k) {
    const double tau0 = (k - 1) / clip.fps, tau1 = k / clip.fps, dt = (tau1 - tau0) / steps;
    clip.stage.speeds_between(tau0, tau1, v);
    clip.stage.bound().speeds(tau0, tau1, chain);
    std::vector<Ellipsoid> p = clip.stage.pose_all(tau0);
    for (int s = 1; s <= steps; ++s) {
      const std::vector<Ellipsoid> q = clip.stage.pose_all(s == steps ? tau1 : tau0 + s * dt);
      for (size_t i = 0; i < p.size(); ++i) {
        CHECK(v[i] <= chain[i]);
        for (int axis = -1; axis < 3; ++axis) {
          const double moved = ovoid::test::moved_point(p[i], q[i], axis);
          ++checked;
          if (!(moved <= v[i] * dt)) {
            CAPTURE(k, s, i, axis, moved, v[i] * dt);
            CHECK(moved <= v[i] * dt);
          }
          if (v[i] > 0) tightest = std::max(tightest, moved / (v[i] * dt));
        }
        if (v[i] > 0) gain = std::max(gain, chain[i] / v[i]);
      }
      p = q;
    }
  }
  CHECK(checked > 0);
  CHECK(tightest > 0.3);  // not vacuous
  CHECK(gain > 1.5);      // the posed lever arms tighten the chain's bound somewhere
  UNSCOPED_INFO("largest displacement / bound " << tightest << ", chain / posed " << gain);
}

TEST_CASE("the second-order separation certificate holds against dense poses on the shared clips",
          "[anim][sweep][data]") {
  // The Taylor certificate (sweep.h, motion_bound.h: the pair's own velocities at an instant and
  // a bound of the accelerations) claims the pair separated for `ahead` seconds after and
  // `behind` before. Checked on every pair within 1.5 scale of touching at the start, middle and
  // end of every interval of 2 s of each clip, at 16 instants of each claimed range.
  const std::string name = GENERATE(as<std::string>{}, "cmu_60_10_salsa_lead_scaled.bvh",
                                    "cmu_131_02_mj_start_walk_stop.bvh", "boxing_toes.bvh");
  CAPTURE(name);
  ClipStage clip(name);
  const int steps = ovoid::test::kSanitizerStride > 1 ? 4 : 16;
  const int stride = ovoid::test::kSanitizerStride > 1 ? 8 : 1;
  long claims = 0, beyond_first_order = 0;
  double reach = 0;  // the largest claimed range / the interval
  for (int k = 1; k <= static_cast<int>(2 * clip.fps); k += stride) {
    const double tau0 = (k - 1) / clip.fps, tau1 = k / clip.fps;
    for (const double tau : {tau0, 0.5 * (tau0 + tau1), tau1}) {
      const std::vector<Ellipsoid> w = clip.stage.pose_all(tau);
      std::vector<std::pair<int, int>> pairs;
      for (int i = 0; i < static_cast<int>(w.size()); ++i) {
        for (int j = i + 1; j < static_cast<int>(w.size()); ++j) {
          if (clip.ellipsoids[i].joint == clip.ellipsoids[j].joint) continue;
          const double s = ovoid::contact(w[i], w[j]).scale;
          if (s > 1 && s < 1.5) pairs.push_back({i, j});
        }
      }
      std::vector<double> speeds;
      clip.stage.speeds_between(tau0, tau1, speeds);
      const std::vector<SweepEvidence> evidence = clip.stage.evidence_at(pairs, tau0, tau1, tau);
      for (size_t p = 0; p < pairs.size(); ++p) {
        const SweepEvidence& e = evidence[p];
        if (e.state != SweepState::Separated) continue;
        const std::pair<double, double> v =
            clip.stage.bound().pair_speeds(pairs[p].first, pairs[p].second, speeds);
        const double first = e.radius(v.first, v.second);
        for (const double range : {e.ahead, -e.behind}) {
          if (range == 0) continue;
          ++claims;
          if (std::abs(range) > first) ++beyond_first_order;
          reach = std::max(reach, std::abs(range) * clip.fps);
          for (int s = 1; s <= steps; ++s) {
            const double t = tau + range * s / steps;
            const double scale = ovoid::contact(clip.stage.pose_one(pairs[p].first, t),
                                                clip.stage.pose_one(pairs[p].second, t))
                                     .scale;
            if (!(scale > 1)) {
              CAPTURE(k, tau, pairs[p].first, pairs[p].second, range, t, scale);
              CHECK(scale > 1);
            }
          }
        }
      }
    }
  }
  UNSCOPED_INFO("claims " << claims << ", beyond the first-order radius " << beyond_first_order
                          << ", largest range / interval " << reach);
  // The sanitizer run samples every 8th interval: about an eighth of the claims.
  const long least = stride > 1 ? 100 / stride : 100;
  CHECK(claims > least);
  CHECK(beyond_first_order > least);  // the second order reaches beyond the first somewhere
  CHECK(reach >= 0.999);              // some claim spans the whole interval
}

TEST_CASE("the continuous check's frames are the discrete check's: same candidates and answers",
          "[anim][sweep][data]") {
  // Continuous mode takes each frame's broad phase from the sweep's swept boxes (the frame's
  // boxes filtered from them): the frame-level work and answers must be the discrete check's.
  const std::string name = GENERATE(as<std::string>{}, "cmu_01_01_forward_jumps.bvh",
                                    "cmu_131_02_mj_start_walk_stop.bvh",
                                    "cmu_60_10_salsa_lead_scaled.bvh", "boxing_toes.bvh");
  CAPTURE(name);
  const Scene scene = scenes_from_clip(ovoid::test::shared_data(name), "").at(0);
  CheckOptions options;
  options.last_frame = ovoid::test::kSanitizerStride > 1 ? 119 : 599;
  CheckOptions discrete = options;
  discrete.discrete = true;
  const CheckResult c = check_scene(scene, options), d = check_scene(scene, discrete);
  REQUIRE(c.continuous);
  CHECK(c.stats.candidate_pairs == d.stats.candidate_pairs);
  CHECK(c.stats.classified == d.stats.classified);
  CHECK(c.stats.contacts == d.stats.contacts);
  // The frames' contacts the sweep solved at the frame already are taken from it, not solved
  // again (the answers below are the same all the same).
  CHECK(d.stats.contacts_known == 0);
  // (The sanitizer run's first 120 frames of cmu_131_02 have no contact at all.)
  if (c.stats.contacts > 0) CHECK(c.stats.contacts_known > 0);
  CHECK(c.stats.contacts_known <= c.stats.contacts);
  CHECK(c.stats.decided_by == d.stats.decided_by);
  // Every pair's sampled frames, collision or contact, as the discrete check found them.
  auto frames = [&](const CheckResult& r) {
    std::map<std::tuple<std::string, std::string, int>, std::vector<std::pair<int, int>>> out;
    for (const auto* list : {&r.collisions, &r.contacts}) {
      const int kind = list == &r.collisions ? 0 : 1;
      for (const PairSummary& p : *list) {
        if (!p.intervals.empty()) out[{r.names[p.a], r.names[p.b], kind}] = p.intervals;
      }
    }
    return out;
  };
  CHECK(frames(c) == frames(d));
  CHECK(d.stats.candidate_pairs > 0);
}
