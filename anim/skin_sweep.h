// ovoid::anim::SkinSweep — a skinned character's own skin pairs between sampled frames
// (docs/continuous.md "Skinned characters", docs/skin.md).
//
// The rule (issue 14): the sweep runs on bounding ellipsoids of the skin's regions that hold the
// region's deformed skin at every instant of the interval, not only at the frames; where two of
// them meet between the frames, the skin is evaluated — deformed and tested exactly on its
// triangles, as at frames — at instants of each meeting interval: its start, its end, the
// deepest instant the sweep found, and kSkinSweepSamples evenly spaced inside. A region pair is
// reported between frames only where its skin intersects at an evaluated instant.
//
// The bounding ellipsoid of region r over [t0, t1]: F_r(t) = K_r P_r(t), P_r(t) the region's
// ellipsoid (skin_bound.h, region_ellipsoids; its smaller semi-axes raised to r_max / 1e6 as
// bound_region does) placed by its joint's world transform at t, scaled about its centre by a
// factor K_r constant over the interval:
//   K_r = (K_r(t0) + K_r(t1)) / 2 + S_r (t1 - t0) / (2 ρ_r),
// where K_r(t_k) = sqrt(L̂ (1 + b)) (1 + 8u) from the largest computed level L̂ of the region's
// deformed vertices in P_r(t_k) (b = level_error_bound, as bound_region: the exact level is at
// most K_r(t_k)²), ρ_r a lower bound of P_r's least semi-axis at any time (its least semi-axis
// in the joint's frame times the placement's scale and, down the chain, each joint's least scale
// factor over its rest and keys), and S_r a bound of how fast a vertex moves away from the point
// that its joint's motion carries. Why it holds: let z_v be vertex v at t0 in the joint's frame
// and q_v(t) = W(t) z_v; the level of q_v(t) in P_r(t) is that of v at t0, at most K_r(t0)², and
// |x_v(t) - q_v(t)| <= S_r (t - t0), so sqrt(level(x_v(t))) <= K_r(t0) + S_r (t - t0) / ρ_r (the
// square root of the level is |D⁻¹Rᵀ(x - c)|, Lipschitz with constant 1 / ρ); likewise from t1, and
// the least of the two lines is at most K_r over the interval. S_r = max_v Σ_i |w_i| V_{j_i} + (K +
// |K - 1|) V_P: linear blend skinning moves v with velocity Σ_i w_i Ẇ_{j_i} y_i (y_i = IBM_i x̄_v,
// in joint j_i's frame), and V_j bounds the speed of any point of joint j's frame within max |y_i|
// of its origin (MotionBound on that sphere); q_v is a point of K P_r(t), K = max(K_r(t0),
// K_r(t1)), and a point W(c + K (z - c)) = K W(z) - (K - 1) W(c) of a scaled ellipsoid moves at
// most (K + |K - 1|) V_P, V_P MotionBound's speed of P_r. F_r's own points move at most
// (K_r + |K_r - 1|) V_P: the speeds sweep_pair (sweep.h) takes. K_r is multiplied by 1 + 1e-9 for
// the rounding of the poses. All speeds are relative to the frame of the lowest common joint of
// the region's joint and its influences (MotionBound::speed_below) — for a pair, of the two
// regions' joints (pair_speeds) — when no joint at or above it changes scale over the interval:
// the motion above is then a similarity of constant scale, which changes no level and scales
// every distance, ρ_r included, alike; world speeds otherwise.
//
// What it can miss: a skin crossing that happens only at instants not evaluated inside a meeting
// interval of the bounding ellipsoids (the skin is not certified between the evaluated instants;
// the bounding ellipsoids are). Intervals with a STEP jump inside stay sampled (counted, and
// warned). Pairs across two skinned characters stay sampled, with the tunnelling warning.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "anim/pose.h"
#include "anim/scene.h"
#include "anim/skin_stage.h"
#include "anim/summary.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// Evenly spaced instants evaluated inside each meeting interval of two bounding ellipsoids,
/// besides its start, its end and its deepest instant found.
inline constexpr int kSkinSweepSamples = 5;

/// Counters of the skin sweep over a check.
struct SkinSweepStats {
  long intervals = 0;        ///< character-intervals swept
  long unswept = 0;          ///< character-intervals left sampled (a STEP jump inside)
  long pair_intervals = 0;   ///< region pair-intervals swept
  long decided_at_ends = 0;  ///< of those, bounding ellipsoids apart from the two ends alone
  long meeting = 0;          ///< of those, bounding ellipsoids meeting strictly between frames
  long instants = 0;         ///< skin poses evaluated between frames
  long pair_tests = 0;  ///< region pairs tested on the triangles at those instants (not culled)
};

/// A region pair whose skin intersects at evaluated instants between frames.
struct SkinBetweenHit {
  int a = -1, b = -1;  ///< name indices, names[a] < names[b]
  /// A run of consecutive evaluated instants (the interval's two frames included) at which the
  /// skin intersects, holding at least one instant between the frames.
  struct Run {
    double t0 = 0.0, t1 = 0.0;  ///< seconds: its first and last instant
    double depth = 0.0;         ///< file units: the largest depth at its instants between frames
    double deepest_time = 0.0;  ///< seconds: that instant
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< from a's skin towards b's
  };
  std::vector<Run> runs;  ///< ascending
};

class SkinSweep {
 public:
  /// `stage` must outlive the sweep; `order` the check's name order.
  SkinSweep(const Scene& scene, SkinStage& stage, const NameOrder& order, double fps,
            double start_time);
  ~SkinSweep();
  SkinSweep(const SkinSweep&) = delete;
  SkinSweep& operator=(const SkinSweep&) = delete;

  /// Per scene character: whether its skin pairs are still sampled only (not swept, or pairs
  /// with another skinned character) — those keep the tunnelling warning.
  std::vector<char> still_sampled() const;
  /// After stage.check_frame for frame k with the joints' world transforms `joints` (per
  /// character): records frame k and sweeps the interval from frame k - 1 when it was recorded.
  /// Leaves the stage's skin state (SkinStage::views) as it found it only up to the skins'
  /// positions: call after the frame's observers.
  void frame(int k, const std::vector<std::vector<Eigen::Affine3d>>& joints);
  /// The pairs whose skin intersects between frames, sorted by names.
  std::vector<SkinBetweenHit> hits() const;
  const SkinSweepStats& stats() const;
  std::vector<std::string> warnings(const std::vector<std::string>& names) const;

  /// For tests: called for every swept interval with the character (scene index), the interval's
  /// offsets from the clip's start, and F_r at any offset in it (region index as Skin::regions).
  using BoundObserver =
      std::function<void(int, double, double, const std::function<Ellipsoid(int, double)>&)>;
  void observe_bounds(BoundObserver observer);

 private:
  struct Impl;
  // The stage's characters (defined in skin_stage.cpp, where they are complete).
  static int characters_of(const SkinStage& stage);
  static int scene_of(const SkinStage& stage, int x);
  static SkinChecker& checker(SkinStage& stage, int x);
  static const std::vector<int>& names_of(const SkinStage& stage, int x);
  static const std::vector<char>& ignored_of(const SkinStage& stage, int x);
  std::unique_ptr<Impl> impl_;
};

/// Adds the skin's between-frames hits to the continuous report (after merge_sweep): each run
/// deeper than `tolerance` at an instant between frames, or joined to a sampled collision frame,
/// goes to the pair's skin collision entry, the others to its contact entry (an entry is made,
/// with no frame intervals and deepest_frame -1, when the pair has none); an entry's deepest
/// instant moves to a deeper one between frames.
void merge_skin_sweep(const std::vector<SkinBetweenHit>& hits, const NameOrder& order,
                      double tolerance, std::vector<PairSummary>& collisions,
                      std::vector<PairSummary>& contacts);

}  // namespace ovoid::anim
