// FCL's continuousCollide against ovoid's continuous check (issue 14, docs/continuous.md):
// per clip, every candidate pair-interval between consecutive sampled frames — the pairs the
// frame loop answers on ellipsoids whose swept boxes over the interval overlap (sweep.h) — is
// given to fcl::continuousCollide as two fcl::Ellipsoidd moving from their poses at frame k - 1
// to those at frame k, and FCL's answer is compared with the times of ovoid's report.
//
// Run: build/bench/ccd_peer [--fps F] CLIP... (prints a markdown table on stdout).
//
// FCL 0.7 offers for two primitive shapes: the naive solver (CCDC_NAIVE: num_max_iterations
// = 10 poses of the motion, t = i / 9, each an fcl::collide, the first colliding one is the
// time of contact) under a rigid motion of each ellipsoid between its two frame poses —
// CCDM_TRANS (translation only, the rotation of the first pose kept throughout, also at t = 1),
// CCDM_LINEAR (InterpMotion: constant linear and angular velocity) or CCDM_SCREW — and
// conservative advancement (CCDC_CONSERVATIVE_ADVANCEMENT), which has no ellipsoid entry in its
// table: it prints "Warning: collision function between node type 12 and node type 12 is not
// supported" and returns -1 (checked once per run below and reported). Neither follows the
// clip's own motion (slerps composed down the chain), so FCL's poses between the frames are not
// the clip's: the comparison shows what a rigid-motion, 10-sample CCD answers on the same
// pair-intervals.
//
// Columns: "pair-int." the candidate pair-intervals; "ovoid meets" those whose interval meets
// ovoid's times (collisions and contacts); "between only" those of them where neither end frame
// meets (found only between frames) and, in brackets, the pairs with such an interval; then per
// FCL motion: pair-intervals FCL reports colliding, of the between-only ones how many FCL misses
// (pairs in brackets: pairs none of whose between-only intervals FCL finds), and FCL reports whose
// time of contact lies outside ovoid's times (by more than 1e-6 s; "no ovoid" in brackets: in a
// pair-interval where ovoid's times have nothing at all).
#include <fcl/geometry/shape/ellipsoid.h>
#include <fcl/math/motion/interp_motion.h>
#include <fcl/narrowphase/continuous_collision.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "anim/check.h"
#include "anim/pair_filter.h"
#include "anim/pose.h"
#include "anim/scene.h"
#include "anim/skin_stage.h"
#include "anim/sweep.h"
#include "core/classify.h"
#include "core/error.h"

namespace {

using namespace ovoid;
using namespace ovoid::anim;

using Times = std::vector<std::pair<double, double>>;

fcl::Transform3d frame_of(const Ellipsoid& e) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = e.rotation();
  t.translation() = e.center();
  return t;
}

/// FCL's answer on one pair-interval: whether it collides, and its time of contact in [0, 1].
struct FclAnswer {
  bool collide = false;
  double toc = 1.0;
  /// Whether ovoid's certified test finds FCL's own two poses at the time of contact separated
  /// (FCL's narrow phase then answered "collide" on a separated pose).
  bool pose_separated = false;
};

Ellipsoid placed(const Ellipsoid& shape, const fcl::Transform3d& tf) {
  return Ellipsoid(tf.translation(), Eigen::Quaterniond(tf.linear()), shape.radii());
}

FclAnswer fcl_ccd(const Ellipsoid& a0, const Ellipsoid& a1, const Ellipsoid& b0,
                  const Ellipsoid& b1, fcl::CCDMotionType motion, fcl::CCDSolverType solver) {
  const fcl::Ellipsoidd ga(a0.radii()(0), a0.radii()(1), a0.radii()(2));
  const fcl::Ellipsoidd gb(b0.radii()(0), b0.radii()(1), b0.radii()(2));
  fcl::ContinuousCollisionRequestd request;  // 10 iterations, toc_err 1e-4, libccd GJK
  request.ccd_motion_type = motion;
  request.ccd_solver_type = solver;
  fcl::ContinuousCollisionResultd result;
  if (motion == fcl::CCDM_LINEAR) {
    // FCL 0.7 builds CCDM_LINEAR's InterpMotion(tf_beg, tf_end), a constructor that leaves the
    // reference point uninitialised (and so its poses meaningless: on cmu_01_01 it reports no
    // collision at all); the five-argument constructor with the reference point at each
    // ellipsoid's centre (its local origin) is the motion meant.
    const fcl::InterpMotion<double> ma(a0.rotation(), a0.center(), a1.rotation(), a1.center(),
                                       fcl::Vector3d::Zero());
    const fcl::InterpMotion<double> mb(b0.rotation(), b0.center(), b1.rotation(), b1.center(),
                                       fcl::Vector3d::Zero());
    fcl::continuousCollide(&ga, &ma, &gb, &mb, request, result);
  } else {
    fcl::continuousCollide(&ga, frame_of(a0), frame_of(a1), &gb, frame_of(b0), frame_of(b1),
                           request, result);
  }
  FclAnswer out{result.is_collide, result.time_of_contact, false};
  if (out.collide) {
    out.pose_separated =
        classify(placed(a0, result.contact_tf1), placed(b0, result.contact_tf2)).relation ==
        Relation::Separated;
  }
  return out;
}

bool overlaps(const Aabb& x, const Aabb& y) {
  return (x.min.array() <= y.max.array()).all() && (y.min.array() <= x.max.array()).all();
}

bool meets(const Times& times, double t0, double t1) {
  for (const auto& t : times)
    if (t.first <= t1 && t.second >= t0) return true;
  return false;
}

bool covers(const Times& times, double t, double slack) {
  for (const auto& x : times)
    if (x.first - slack <= t && t <= x.second + slack) return true;
  return false;
}

struct MotionCount {
  MotionCount(const char* n, fcl::CCDMotionType t) : name(n), type(t) {}
  const char* name;
  fcl::CCDMotionType type;
  long collide = 0;
  long missed_between = 0;
  long missed = 0;  // pair-intervals ovoid meets that FCL does not report
  std::set<std::pair<int, int>> found_between_pairs;
  long outside = 0;
  long no_ovoid = 0;
  long outside_separated = 0;  // of `outside`: FCL's own pose certified separated
  double seconds = 0;
};

void run_clip(const std::string& path, double fps_option) {
  const Scene scene = load_scene_or_clip(path);
  CheckOptions options;
  options.fps = fps_option;
  const CheckResult report = check_scene(scene, options);
  const size_t n = report.names.size();
  // Per pair (i < j, scene indices): ovoid's times and its sampled meeting frames.
  std::map<std::pair<int, int>, Times> times;
  std::map<std::pair<int, int>, std::set<int>> frames;
  std::set<std::pair<int, int>> only_between;  // the report's between_frames entries
  for (const auto* list : {&report.collisions, &report.contacts}) {
    for (const PairSummary& p : *list) {
      const std::pair<int, int> key{std::min(p.a, p.b), std::max(p.a, p.b)};
      if (p.intervals.empty()) only_between.insert(key);
      Times& t = times[key];
      t.insert(t.end(), p.times.begin(), p.times.end());
      for (const auto& iv : p.intervals)
        for (int k = iv.first; k <= iv.second; ++k) frames[key].insert(k);
    }
  }

  ScenePoser poser(scene);
  std::vector<std::string> names = poser.names();
  SkinStage skin(scene, names, false);
  poser.pose_rest();
  const PairFilter filter(scene, poser.ellipsoids(), poser.world(), poser.names(), skin.on_skin());
  SweepStage sweep(
      scene, poser.ellipsoids(), [&filter](int i, int j) { return filter.checked(i, j); },
      report.fps, report.start_time);

  std::vector<MotionCount> motions = {MotionCount("TRANS", fcl::CCDM_TRANS),
                                      MotionCount("LINEAR", fcl::CCDM_LINEAR),
                                      MotionCount("SCREW", fcl::CCDM_SCREW)};
  long candidates = 0, ovoid_meets = 0, between_only = 0;
  std::set<std::pair<int, int>> between_pairs;
  std::vector<Ellipsoid> w0, w1;
  std::vector<double> speeds;
  std::vector<Aabb> boxes(n);
  bool ca_tried = false;
  double ca_answer = 0;
  for (int k = report.first_frame; k <= report.last_frame; ++k) {
    poser.pose_frame(k, report.fps, false);
    w1 = poser.world();
    if (k == report.first_frame) {
      w0 = w1;
      continue;
    }
    const double tau0 = (k - 1) / report.fps, tau1 = k / report.fps;
    const double t0 = report.time_of(k - 1), t1 = report.time_of(k);
    sweep.speeds_between(tau0, tau1, speeds);
    for (size_t i = 0; i < n; ++i) {
      const Aabb b0 = w0[i].aabb(), b1 = w1[i].aabb();
      const double grow = speeds[i] * (tau1 - tau0) * 0.5 * (1 + 1e-9);
      boxes[i].min = b0.min.cwiseMin(b1.min).array() - grow;
      boxes[i].max = b0.max.cwiseMax(b1.max).array() + grow;
    }
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i + 1; j < n; ++j) {
        const int a = static_cast<int>(i), b = static_cast<int>(j);
        const std::pair<int, int> key{a, b};
        const auto found = times.find(key);
        const bool ovoid = found != times.end() && meets(found->second, t0, t1);
        if (!ovoid && !(filter.checked(a, b) && overlaps(boxes[i], boxes[j]))) continue;
        ++candidates;
        bool between = false;
        if (ovoid) {
          ++ovoid_meets;
          const std::set<int>& f = frames[key];
          between = !f.count(k - 1) && !f.count(k);
          if (between) {
            ++between_only;
            between_pairs.insert(key);
          }
        }
        if (!ca_tried) {
          ca_tried = true;
          std::cerr << "fcl conservative advancement on two ellipsoids says:\n";
          ca_answer = fcl_ccd(w0[i], w1[i], w0[j], w1[j], fcl::CCDM_TRANS,
                              fcl::CCDC_CONSERVATIVE_ADVANCEMENT)
                          .toc;
        }
        for (MotionCount& m : motions) {
          const auto clock = std::chrono::steady_clock::now();
          const FclAnswer f = fcl_ccd(w0[i], w1[i], w0[j], w1[j], m.type, fcl::CCDC_NAIVE);
          m.seconds +=
              std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
          if (between) {
            if (f.collide) {
              m.found_between_pairs.insert(key);
            } else {
              ++m.missed_between;
            }
          }
          if (!f.collide) {
            m.missed += ovoid;
            continue;
          }
          ++m.collide;
          const double t = t0 + f.toc * (t1 - t0);
          if (!ovoid || !covers(found->second, t, kSweepTimeTolerance)) {
            ++m.outside;
            m.no_ovoid += !ovoid;
            m.outside_separated += f.pose_separated;
          }
        }
      }
    }
    std::swap(w0, w1);
  }
  std::string name = path.substr(path.find_last_of('/') + 1);
  std::printf("| %s | %g | %d | %ld | %ld | %ld (%zu; %zu) |", name.c_str(), report.fps,
              report.frames, candidates, ovoid_meets, between_only, between_pairs.size(),
              only_between.size());
  for (const MotionCount& m : motions) {
    size_t pairs_missed = 0;
    for (const auto& p : between_pairs) pairs_missed += !m.found_between_pairs.count(p);
    size_t only_missed = 0;
    for (const auto& p : only_between)
      only_missed += between_pairs.count(p) && !m.found_between_pairs.count(p);
    std::printf(" %ld / %ld / %ld (%zu; %zu) / %ld (%ld; %ld) |", m.collide, m.missed,
                m.missed_between, pairs_missed, only_missed, m.outside, m.no_ovoid,
                m.outside_separated);
  }
  double fcl_seconds = 0;
  for (const MotionCount& m : motions) fcl_seconds += m.seconds;
  std::printf(" %.2f s | %.3f s |\n", fcl_seconds / motions.size(), report.stats.seconds);
  std::fflush(stdout);
  std::cerr << "  (returned " << ca_answer << ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  double fps = 0;
  std::vector<std::string> clips;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--fps" && i + 1 < argc) {
      fps = std::atof(argv[++i]);
    } else if (arg == "--help" || arg == "-h") {
      std::cout << "usage: ccd_peer [--fps F] CLIP...\n";
      return 0;
    } else {
      clips.push_back(arg);
    }
  }
  if (clips.empty()) {
    std::cerr << "usage: ccd_peer [--fps F] CLIP...\n";
    return 2;
  }
  std::printf(
      "| clip | fps | frames | pair-intervals | ovoid meets | between only (pairs) | FCL TRANS | "
      "FCL LINEAR | FCL SCREW | FCL a motion | ovoid check |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  try {
    for (const std::string& c : clips) run_clip(c, fps);
  } catch (const ovoid::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
