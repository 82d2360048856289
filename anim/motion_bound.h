// ovoid::anim::MotionBound — how fast any point of a scene ellipsoid can move over a time interval
// under the clip's own interpolation.
//
// Motion model (clip.h): between two keys a joint's rotation is a shortest-arc slerp (constant
// angular speed θ / Δt, θ the angle between the keys), its translation and scale a lerp (constant
// velocity); STEP channels hold and then jump at their keys; outside its keyed range a channel is
// constant. World transforms compose down the chain: W_j = W_parent(j) L_j, L_j(y) = t_j + R_j
// (S_j ∘ y). A point p = W_b(z) of an ellipsoid on bone b (z in b's frame) then moves with
//   dp/dt = Σ_{j on the chain root..b} W'_parent(j) (ṫ_j + Ṙ_j S_j y_j + R_j Ṡ_j y_j),
// y_j = L_{j+1} ∘ ... ∘ L_b (z) the point in joint j's frame and W' the linear part (product rule
// on the composition). Bounding each factor by its maximum over the clip:
//   |dp/dt| <= Σ_j G_j (|ṫ_j| + (ω_j s_j + |ṡ_j|) Y_j),
// G_j >= the operator norm of W'_parent(j) (placement scale times the ancestors' largest scale
// factors over rest and keys), s_j >= |S_j|, Y_j >= |y_j| (Y_b = |centre| + largest radius of the
// ellipsoid in bone space; Y_parent(c) = max |t_c| + s_c Y_c). ω_j, |ṫ_j|, |ṡ_j| are the largest of
// the key segments the interval meets, so the bound holds over the whole interval with no split at
// key times (only STEP jumps split: step_times()).
//
// Lever arms from the posed ends (speeds() with PosedEnds, characters posed with similarities):
// for a similarity W'_parent(j) = σQ, |W'_parent(j) Ṙ_j S_j y_j| = σ|ω_j × R_j S_j y_j| <=
// ω_j |p - o_j|, o_j = W_j(0) the joint's world pivot, so joint j's rotation term is at most ω_j
// times the world distance from o_j to p. Over [t0, t1] that distance is at most
// |c(t_k) - o_j(t_k)| + r_max(t_k) + (V_p + V_o)|t - t_k| from either end k (triangle inequality;
// V the chain bound above, V_o <= V_p as o_j's chain terms are a subset of p's with smaller lever
// arms), hence at most (L_0 + L_1) / 2 + V_p (t1 - t0) with L_k = |c(t_k) - o_j(t_k)| + r_max(t_k).
// The term taken is ω_j min(G_j s_j Y_j, that), the chain's lever arm Y_j (a sum of the largest
// bone lengths, the chain stretched straight) replaced by the pose's own reach where smaller.
//
// Pairs on one character: the joints at and above their lowest common joint move both rigidly
// (pair_speeds), so their relative speed bound leaves those links out.
//
// Second order (the sweep's Taylor certificate, sweep.h), characters posed with similarities and
// no animated scale on the links used: inside a key segment a slerp has a constant body angular
// velocity ω_b (R(t) = R_k exp(u Θ)), so joint j's world angular velocity w_j = Q_j ω_b and its
// translation velocity a_j = σ_p Q_p ṫ_j (ṫ_j constant) change only through the rotation of the
// frames above: |ẇ_j| <= Ω_p ω_j, |ȧ_j| <= Ω_p |a_j|, Ω_p <= W_j = Σ ω_i over j's ancestors in the
// chain. A point p of the ellipsoid moves with v(p) = Σ_j (a_j + w_j × (p - o_j)), so
//   |dv/dt| <= Σ_j [W_j (|a_j| + 2 ω_j R_j) + ω_j V_{j..b}],
// R_j >= |p - o_j| over the interval (the rotation term above divided by ω_j) and V_{j..b} the sum
// of the link terms from j down to the bone (|v(p) - v(o_j)| <= W_j R_j + V_{j..b}). For a pair on
// one character the chain is cut at the lowest common joint, whose frame is then the reference
// (its own motion moves both rigidly). Valid inside one key segment of every channel used: the
// sweep limits the certificate to the nearest key.
//
// Precision: ω is taken from normalised keys, multiplied by kMotionSafety (1 + 1e-3: keys that are
// unit only to single precision, Eigen's nlerp fallback for nearly equal keys, rounding of the
// sums); the bound is a speed in file units per second.
#pragma once

#include <utility>
#include <vector>

#include "anim/pose.h"
#include "anim/scene.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// Relative margin on every speed bound (see the header comment).
inline constexpr double kMotionSafety = 1.001;

/// World positions at an interval's two ends, for the lever arms of the posed ends (see above).
struct PosedEnds {
  /// Per character, per joint: the joint's world pivot W_j(0) at tau0 and at tau1 (only the
  /// characters posed with similarities are read).
  const std::vector<std::vector<Eigen::Vector3d>>* pivots0 = nullptr;
  const std::vector<std::vector<Eigen::Vector3d>>* pivots1 = nullptr;
  /// The scene ellipsoids at tau0 and at tau1.
  const std::vector<Ellipsoid>* world0 = nullptr;
  const std::vector<Ellipsoid>* world1 = nullptr;
};

class MotionBound {
 public:
  /// The bound for the scene's ellipsoids (scene order, ScenePoser::ellipsoids()).
  MotionBound(const Scene& scene, const std::vector<SceneEllipsoid>& ellipsoids);

  /// Per ellipsoid: an upper bound of the speed of any of its points (file units per second) over
  /// the offsets [tau0, tau1] from each clip's start (clip time start_c + tau). Written into
  /// `speeds` (resized). With `ends` (the poses at tau0 and tau1), the rotation terms of the
  /// characters posed with similarities use the posed lever arms where smaller.
  void speeds(double tau0, double tau1, std::vector<double>& speeds,
              const PosedEnds* ends = nullptr) const;
  /// speeds() in two steps, so that only the ellipsoids that need it pay for the posed lever
  /// arms: loose_speeds() is speeds() without `ends`; tighten(e, tau1 - tau0, ends, speeds) then
  /// lowers speeds[e] (and the link terms pair_speeds() reads) to speeds()'s with `ends`.
  void loose_speeds(double tau0, double tau1, std::vector<double>& speeds) const;
  void tighten(int e, double span, const PosedEnds& ends, std::vector<double>& speeds) const;

  /// For a pair of ellipsoids (i, j), after speeds(): bounds of their speeds relative to the
  /// frame of their lowest common joint L when both are on one character posed with similarities
  /// whose joints at and above L keep their scale over the interval — the motion of L and its
  /// ancestors moves both rigidly and changes neither distance nor depth, so only the links below
  /// L count. Otherwise (two characters, non-uniform or animated common scale) the world speeds.
  std::pair<double, double> pair_speeds(int i, int j, const std::vector<double>& speeds) const;

  /// The frame in which a pair's relative motion is taken for the second-order certificate
  /// (sweep.h): the pair's lowest common joint when pair_speeds() leaves the links above it out,
  /// else the world; `links_a`, `links_b` the links of each chain below it (bone upwards).
  struct PairFrame {
    bool taylor = false;  ///< both characters posed with similarities, no animated scale used
    int character = -1;   ///< of the frame joint (-1: the world)
    int joint = -1;       ///< the frame joint (-1: the world; the placement is static)
    size_t links_a = 0, links_b = 0;
    /// After speeds(): bound of |d²x/dt²| in that frame (file units / s²), any point x of either
    /// ellipsoid over the interval, summed over the pair (header comment, second order).
    double acceleration = 0.0;
  };
  PairFrame pair_frame(int i, int j) const;
  /// The joints of ellipsoid e's chain, bone upwards (the links of the header comment).
  int chain_joint(int e, size_t link) const { return chains_[e].links[link].joint; }
  /// Seconds: the longest key spacing of any uniformly spaced track (clip.cpp snaps sampling
  /// times within 1e-9 of a key spacing to the key).
  double max_key_step() const { return max_key_step_; }
  /// After speeds(): a bound of ellipsoid i's speed relative to the frame of `joint` (a joint on
  /// its chain: the bone or an ancestor) — the links below it only — when its character is posed
  /// with similarities and no joint at or above `joint` changes scale over the interval (their
  /// motion is then a similarity of constant scale, which changes no level and scales every
  /// distance alike); otherwise, or when `joint` is not on the chain, the world speed.
  double speed_below(int i, int joint, const std::vector<double>& speeds) const;

  /// Offsets from the clips' starts (sorted, unique) at which a STEP channel jumps: the motion
  /// is continuous between them.
  const std::vector<double>& step_times() const { return step_times_; }

 private:
  /// The lowest common joint of ellipsoids i and j (one character): its index on each chain (bone
  /// upwards) — the first link of j's chain that is on i's — or the chains' lengths when none is
  /// (two roots of one skeleton).
  std::pair<size_t, size_t> common_link(int i, int j) const;
  struct Channel {
    const std::vector<double>* times = nullptr;  // key times (clip seconds)
    std::vector<double> speed;                   // per key segment
    mutable size_t hint = 0;                     // the segment of the last query's start
  };
  struct JointMotion {
    Channel rotation, translation, scale;  // ω (rad/s), |ṫ| (units/s), max |ṡ_i| (1/s)
    double max_scale = 1.0;                // s_j
  };
  struct ChainLink {
    int joint = -1;
    double g = 1.0;  // G_j
    double y = 0.0;  // Y_j
  };
  struct EllipsoidChain {
    int character = -1;
    std::vector<ChainLink> links;
  };

  std::vector<double> starts_;                    // per character: the clip's start
  std::vector<std::vector<JointMotion>> joints_;  // per character, per joint
  std::vector<EllipsoidChain> chains_;            // per scene ellipsoid
  std::vector<double> step_times_;
  std::vector<char> similar_;  // per character: every scale uniform (rest and keys)
  /// Whether the character is posed with similarities (uniform scales and placement).
  std::vector<char> posed_similar_;
  /// The acceleration bound of ellipsoid e's `links` lowest links, after speeds().
  double acceleration(int e, size_t links) const;

  double max_key_step_ = 0.0;
  mutable std::vector<std::vector<double>> link_terms_;     // scratch: per ellipsoid, per link
  mutable std::vector<std::vector<double>> link_rotation_;  // its rotation part, ω_j R_j
  mutable std::vector<char> tightened_;  // per ellipsoid: link_rotation_ is this interval's
  mutable std::vector<std::vector<double>> joint_terms_;  // scratch: per character, per joint
};

}  // namespace ovoid::anim
