// ovoid::anim sweep stage — certified checking between sampled frames (docs/continuous.md).
//
// Between two consecutive sampled instants every joint follows the clip's own interpolation
// (motion_bound.h), so each ellipsoid moves continuously and no point of it moves faster than its
// MotionBound speed V. For a pair (A, B) and an interval [t0, t1] the stage either proves the
// pair separated throughout, or finds the sub-intervals where it meets (overlaps or touches) to
// within kSweepTimeTolerance, or — past kSweepMaxEvaluations poses — reports what is left
// undecided. It never drops a pair-interval silently.
//
// Certificates (one pose, both ellipsoids at one instant t), each checked with its own rounding
// margin, so that they hold whatever produced the plane or the point:
//   - separated: a unit direction n with gap g = min_B n·x - max_A n·x = -h_B(-n) - h_A(n) > 0
//     (h the support function, h(n) = n·c + |D Rᵀ n|). Every point of A is below and every point
//     of B above the slab of width g; each moves at most V (t' - t), so the pair stays separated
//     for |t' - t| < g / (V_A + V_B). n: the centre line first (no solve), then the
//     Perram–Wertheim plane (core/contact.h), which is the best direction near contact;
//   - overlapping: a point x inside both with level ρ_X² = |D⁻¹Rᵀ(x - c_X)|² < 1: the ball of
//     radius (1 - ρ_X) r_min(X) about x lies in X, so x stays in both for |t' - t| < min over X of
//     (1 - ρ_X) r_min(X) / V_X. x: the Perram–Wertheim contact point. Or a point carried by one
//     ellipsoid (its centre, which stays in it) at depth m = (1 - ρ) r_min in the other: it stays
//     in both for |t' - t| < m / (V_A + V_B); the larger radius is taken;
//   - separated, second order (SweepStage, characters posed with similarities): the pair's exact
//     velocities at t under the clip's interpolation and a bound M of every point's acceleration
//     (motion_bound.h) keep the gap above g + s Δ - M Δ² / 2, s the certified rate of the gap
//     forwards (or backwards); separated until its root, within the key segment
//     (SweepEvidence::ahead, behind; docs/continuous.md);
//   - neither (touching, or too close to call): radius 0.
// Subdivision: an interval whose end certificates cover it is decided; otherwise it is split at
// the middle of its uncovered part (apart at one end and overlapping at the other: at the regula
// falsi point of the Perram–Wertheim scale, bisecting after a split that kept more than half),
// down to kSweepLeafFraction of kSweepTimeTolerance, where
// the uncovered part is counted as meeting (conservative: it is within V times that of contact,
// or in contact); meeting pieces closer than kSweepTimeTolerance are merged. A pair-interval that
// overlaps at both its ends (the samples) is counted as meeting throughout: a brief separation
// inside a contact is not resolved (the times stay a superset of the contact; the ends of each
// contact are found). Likewise a pair-interval overlapping at one end only is swept from its
// other end alone: from the separated end to the first meeting instant found (to the tolerance),
// and from there to the overlapping end counted as meeting — the contact's start (or end) is
// found, a separation and re-contact inside the same interval is not resolved. That sweep is a
// conservative advancement: each pose is placed where its certificate back towards the
// certified frontier should just reach it, short of the meeting instant the Perram–Wertheim scale
// predicts (secant and regula falsi), and its certificate ahead moves the frontier; a pose apart
// by less than V times half a leaf where it reaches the frontier is a graze, counted as meeting
// as a leaf is.
//
// The exact static test (ovoid::classify) still decides the sampled instants: check.cpp adds
// every sampled meeting frame to the times found here.
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "anim/motion_bound.h"
#include "anim/pair_filter.h"
#include "anim/pose.h"
#include "core/broadphase.h"
#include "core/contact.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// Seconds: the sweep locates the start and end of a contact to within this.
inline constexpr double kSweepTimeTolerance = 1e-6;
/// The uncovered part of an interval is counted as meeting once it is shorter than this fraction
/// of the tolerance (so that a start or end lands within the tolerance, with room for a graze).
inline constexpr double kSweepLeafFraction = 1.0 / 4;
/// Seconds: a piece of an interval that overlaps at both ends and is at most this long is
/// counted as meeting throughout (a separation that brief inside a contact is not resolved).
inline constexpr double kSweepContactGap = 1e-4;
/// Poses evaluated per pair and interval before what is left is reported undecided.
inline constexpr int kSweepMaxEvaluations = 2000;
/// Seconds: STEP channels jump at their keys; the sweep checks up to this before a jump (the
/// pose just before it) and from the jump on. A contact that exists only in this gap is missed.
inline constexpr double kSweepStepGap = 1e-8;
/// Poses of the golden-section search for the deepest instant of the meeting part of a
/// pair-interval overlapping at one end only (swept from its separated end).
inline constexpr int kSweepSideDeepestSteps = 10;
/// Where, as a fraction of that part from its overlapping end, a first pose (and a second
/// half-way) tells whether the part deepens towards that end (then the search is not run).
inline constexpr double kSweepSideProbe = 0.01;
/// Poses of the golden-section search for the deepest instant of a contact interval.
inline constexpr int kSweepDeepestSteps = 24;

enum class SweepState : unsigned char { Separated, Overlapping, Unknown };

/// What one pose of a pair proves, independently of the speeds.
struct SweepEvidence {
  SweepState state = SweepState::Unknown;
  double gap = 0.0;       ///< Separated: certified distance lower bound, file units
  double margin_a = 0.0;  ///< Overlapping: certified depth of x inside a, file units
  double margin_b = 0.0;  ///< and inside b
  /// Overlapping: certified depth inside one ellipsoid of a point carried by the other (its
  /// centre), file units — it stays in both while the two move apart by less than this.
  double margin_carried = 0.0;
  bool solved = false;  ///< the Perram–Wertheim contact was computed (contact valid)
  /// Separated: `gap` is an earlier instant's, less the speed bound's motion since (the slab
  /// moves with the pair's frame: `normal` is not this instant's, and nothing else is known).
  bool carried = false;
  /// The Perram–Wertheim λ of the slab's normal (the contact's, or a neighbouring pose's carried
  /// by warm_evidence); < 0: none.
  double lambda = -1.0;
  Contact contact{};  ///< when solved
  /// Separated: the slab's unit normal (from a towards b) that gives `gap`.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  /// Separated: seconds the separation is certain to last forwards / backwards by the
  /// second-order (Taylor) certificate of the pair's own velocities (SweepStage; 0: none).
  double ahead = 0.0, behind = 0.0;
  /// Seconds the state is certain to last either way for speeds va, vb (file units / s).
  double radius(double va, double vb) const;
  /// Forwards / backwards: the larger of radius() and the second-order certificate.
  double radius_ahead(double va, double vb) const { return std::max(radius(va, vb), ahead); }
  double radius_behind(double va, double vb) const { return std::max(radius(va, vb), behind); }
};

/// The cheap certificate: the separating slab across the centre line (no contact solve).
SweepEvidence centre_line_evidence(const Ellipsoid& a, const Ellipsoid& b);
/// The full certificate from the Perram–Wertheim contact of a and b.
SweepEvidence contact_evidence(const Ellipsoid& a, const Ellipsoid& b);
/// The slab across the Perram–Wertheim direction at a given λ in (0, 1), without the solve:
/// n ∝ ((1 - λ) Σ_A + λ Σ_B)⁻¹ (c_B - c_A), Σ = M Mᵀ the ellipsoids' shape matrices (Perram &
/// Wertheim 1985, the contact function's normal; core/contact.cpp in A's frame) — the contact
/// normal at the maximising λ, and close to it at a neighbouring pose's λ. Any unit direction
/// gives a certified slab: Separated where its gap is positive, else Unknown (not solved).
SweepEvidence warm_evidence(const Ellipsoid& a, const Ellipsoid& b, double lambda);

/// One pair's outcome over one interval.
struct SweepOutcome {
  std::vector<std::pair<double, double>> meeting;    ///< ascending, disjoint (seconds)
  std::vector<std::pair<double, double>> undecided;  ///< ascending (seconds)
  int evaluations = 0;                               ///< poses evaluated inside the interval
  /// The deepest evaluated instant inside `meeting` (least Perram–Wertheim s); time < 0: none.
  double deepest_time = -1.0;
  Contact deepest{};
};

/// The pair's poses at time t (seconds): (a, b).
using PairPose = std::function<std::pair<Ellipsoid, Ellipsoid>(double)>;

/// Adds the second-order radii (SweepEvidence::ahead, behind) to the evidence of the pair's poses
/// (a, b) at time t.
using PairRefine = std::function<void(double, const Ellipsoid&, const Ellipsoid&, SweepEvidence&)>;

/// Sweeps one pair over [t0, t1], the pair moving continuously with speeds at most va, vb (file
/// units per second), from the evidence e0, e1 of its poses at t0 and t1; `refine`, when given,
/// adds the second-order radii to the evidence of each pose evaluated.
SweepOutcome sweep_pair(const PairPose& pose, double t0, double t1, const SweepEvidence& e0,
                        const SweepEvidence& e1, double va, double vb,
                        double tolerance = kSweepTimeTolerance,
                        int max_evaluations = kSweepMaxEvaluations,
                        const PairRefine* refine = nullptr);

/// Counters of the sweep over a check.
struct SweepStats {
  long pair_intervals = 0;   ///< candidate pairs summed over intervals
  long decided_at_ends = 0;  ///< of those, decided from the two end poses (no subdivision)
  long evaluations = 0;      ///< poses evaluated between samples
  long undecided = 0;        ///< pair-intervals with an undecided part
};

/// What the sweep found for one pair over the whole check (times in seconds of clip time of
/// the first character, like CheckResult::time_of).
struct SweptPair {
  /// Scene ellipsoid indices, a before b in the stage's order (SweepStage's `rank`: the report's
  /// name order in a check); `deepest` is contact(a, b), its normal from a towards b.
  int a = -1, b = -1;
  std::vector<std::pair<double, double>> meeting;
  std::vector<std::pair<double, double>> undecided;
  bool has_deepest = false;  ///< whether deepest_time and deepest are set
  double deepest_time = 0.0;
  Contact deepest{};
};

/// A pair whose sweep ran out of evaluations somewhere: the times left undecided.
struct UndecidedPair {
  int a = -1, b = -1;  ///< names[a] < names[b]
  std::vector<std::pair<double, double>> times;
};

class SweepStage {
 public:
  /// `checked(i, j)`: whether the frame loop answers pair (i, j) on its ellipsoids. `rank`: per
  /// scene ellipsoid, its place in the order pairs are taken in (a pair (i, j) is swept as
  /// (i, j) when rank[i] < rank[j]: NameOrder::rank, so that each pair's contacts are the
  /// report's, a before b by name); empty: index order.
  SweepStage(const Scene& scene, const std::vector<SceneEllipsoid>& ellipsoids,
             std::function<bool(int, int)> checked, double fps, double start_time,
             std::vector<int> rank = {});

  /// Sweeps the interval from frame k - 1 to frame k, whose world ellipsoids are w0 and w1;
  /// `joints1`, when given, the joints' world similarities at frame k of the characters posed
  /// with similarities (ScenePoser::similarities(): the same composition), so that they are not
  /// posed again; `boxes1`, when given, w1's boxes (Ellipsoid::aabb()).
  void interval(int k, const std::vector<Ellipsoid>& w0, const std::vector<Ellipsoid>& w1,
                const std::vector<std::vector<Similarity>>* joints1 = nullptr,
                const std::vector<Aabb>* boxes1 = nullptr);

  /// The pose of every scene ellipsoid at offset tau (seconds from each clip's start).
  std::vector<Ellipsoid> pose_all(double tau);
  /// Ellipsoid i at offset tau.
  Ellipsoid pose_one(int i, double tau);
  /// The speed bounds the sweep uses over offsets [tau0, tau1] (MotionBound::speeds with the
  /// lever arms of the poses at both ends), per scene ellipsoid, file units per second.
  void speeds_between(double tau0, double tau1, std::vector<double>& out);
  const MotionBound& bound() const { return bound_; }
  /// The evidence the sweep takes for each pair (i, j) at offset tau in [tau0, tau1] (the
  /// Perram–Wertheim certificate with its second-order radii for that interval), as inside
  /// sweep_pair; for tests.
  std::vector<SweepEvidence> evidence_at(const std::vector<std::pair<int, int>>& pairs, double tau0,
                                         double tau1, double tau);

  /// Per pair that met or stayed undecided anywhere, indexed as the pairs were first seen.
  const std::vector<SweptPair>& pairs() const { return pairs_; }
  /// The least Perram–Wertheim scale found on [t0, t1] (seconds, as SweptPair) by a
  /// golden-section search of kSweepDeepestSteps poses (not certified: s(t) need not be
  /// unimodal), as (time, contact).
  std::pair<double, Contact> deepest_in(int a, int b, double t0, double t1);
  const SweepStats& stats() const { return stats_; }
  /// After interval(k, ...) given `boxes1`: the pairs whose swept boxes over the interval's last
  /// piece overlap, a superset of those whose boxes at frame k (boxes1) overlap, so that the
  /// frame's broad phase need not run; nullptr when that piece did not end at frame k or had no
  /// boxes1.
  const std::vector<BoxPair>* frame_candidates(int k) const {
    return frame_candidates_tau_ == k / fps_ ? &broad_.pairs() : nullptr;
  }
  /// After interval(k, ...): contact(w1[a], w1[b]) of frame k's ellipsoids when the sweep
  /// solved it for pair (a, b) in that order at frame k (a pair that overlaps there always is),
  /// so that the frame's narrow phase need not solve it again; else nullptr.
  const Contact* frame_contact(int k, int a, int b) const;
  double start_time() const { return start_time_; }

 private:
  struct CharacterPose;
  void piece(double tau0, double tau1, const std::vector<Ellipsoid>& w0,
             const std::vector<Ellipsoid>& w1, bool end_is_frame,
             const std::vector<Aabb>* boxes1 = nullptr);
  void record(int a, int b, const SweepOutcome& outcome);
  // The second-order certificate (sweep.cpp, docs/continuous.md): the velocity of ellipsoid e's
  // centre and its bone's angular velocity at offset tau relative to the frame joint `top` of
  // character c (-1: the world), over its `links` lowest links, taken on the key segments after
  // (ahead) or before tau; `limit` is lowered to the seconds to the nearest key of those links.
  // `centre`: the ellipsoid's centre at tau.
  void chain_rates(int e, int top, size_t links, double tau, bool ahead,
                   const Eigen::Vector3d& centre, Eigen::Vector3d& velocity, Eigen::Vector3d& omega,
                   double& limit);
  // A joint's local translation velocity and body angular velocity (cached per joint and side
  // for the last offset asked: an interval asks ahead of tau0 and behind tau1).
  void joint_rates(int c, int j, double tau, bool ahead, Eigen::Vector3d& velocity,
                   Eigen::Vector3d& omega, double& limit);
  void joint_rates_uncached(int c, int j, double tau, bool ahead, Eigen::Vector3d& velocity,
                            Eigen::Vector3d& omega, double& limit);
  struct JointRates {
    double tau = std::numeric_limits<double>::quiet_NaN();
    double limit = 0.0;  // seconds from tau to the nearest key ahead / behind
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
  };
  std::vector<std::vector<std::array<JointRates, 2>>> rates_;  // [character][joint][ahead]
  // Per character and joint: the rates of the key segments last asked for (an interval's
  // certificates ahead of tau0, behind tau1 and at its poses between all ask for the same
  // segments).
  struct SegmentRates {
    bool valid = false;
    size_t translation = 0, rotation = 0;            // the moving segments, or SIZE_MAX where none
    size_t hint_translation = 0, hint_rotation = 0;  // the segments found last (key_segment)
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
  };
  std::vector<std::vector<SegmentRates>> segments_;  // [character][joint]
  // The last chain rates of a pair at an instant, per side (index 1 ahead): an end's
  // certificate is refined again after its contact solve, with the same rates.
  struct PairRates {
    int a = -1, b = -1;
    double tau = std::numeric_limits<double>::quiet_NaN();
    double limit = 0.0;  // seconds to the nearest key of the chains' links (from infinity)
    Eigen::Vector3d v_a, w_a, v_b, w_b;
  };
  PairRates pair_rates_[2];
  // Per character and joint, per side (index 1 ahead): the chain recurrence's state after the
  // joint's link (chain_rates), relative to the frame joint `top` at offset tau, and the nearest
  // key of the links from top down to it; chains through one joint (a hand's fingers and thumb)
  // share it.
  struct ChainState {
    double tau = std::numeric_limits<double>::quiet_NaN();
    int top = -2;
    double limit = 0.0;
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
  };
  std::vector<std::vector<std::array<ChainState, 2>>> chain_states_;  // [character][joint][ahead]
  void refine(int i, int j, const MotionBound::PairFrame& frame, double va, double vb, double tau0,
              double tau1, double tau, bool ahead, bool behind, const Ellipsoid& a,
              const Ellipsoid& b, SweepEvidence& e);

  const Scene& scene_;
  std::vector<SceneEllipsoid> ellipsoids_;
  std::function<bool(int, int)> checked_;
  double fps_, start_time_;
  std::vector<int> rank_;
  MotionBound bound_;
  std::vector<double> speeds_;
  std::vector<Aabb> boxes_;
  std::vector<Aabb> hull_;       // per ellipsoid: the hull of its boxes at the piece's two ends
  std::vector<char> tight_;      // per ellipsoid: its speed bound tightened for this piece
  std::vector<Aabb> end_boxes_;  // the boxes of the last piece's end poses, at end_boxes_tau_
  double end_boxes_tau_ = std::numeric_limits<double>::quiet_NaN();
  SweepAndPrune broad_;
  double frame_candidates_tau_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<SweptPair> pairs_;
  std::vector<int> pair_index_;  // per slot i * n + j (i < j): index into pairs_, or -1
  // Evidence at the last interval's end, per slot, valid when its tau matches.
  // Per slot an index into ends_ (-1: none yet): 4 bytes a slot, the evidence only for pairs
  // that were swept at a frame.
  struct EndEvidence {
    double tau = std::numeric_limits<double>::quiet_NaN();
    SweepEvidence evidence;
  };
  std::vector<int> end_index_;
  std::vector<EndEvidence> ends_;
  /// Whether pair (lo, hi), lo < hi, is taken in that order (rank_), else as (hi, lo).
  bool in_order(int lo, int hi) const { return rank_.empty() || rank_[lo] < rank_[hi]; }
  const EndEvidence* end_at(size_t slot, double tau) const {
    const int at = end_index_[slot];
    return at >= 0 && ends_[at].tau == tau ? &ends_[at] : nullptr;
  }
  // Per character and joint: the world transform at offset tau — the frames' (frames_) or posed
  // chain by chain (ChainPoser, the frames' composition).
  const Similarity& similar_world(int c, int j, double tau);
  const Eigen::Affine3d& affine_world(int c, int j, double tau) {
    return chains_[c].affine(j, tau);
  }
  std::vector<ChainPoser> chains_;
  // Per character posed with similarities: the joints at the last two frames (ScenePoser's, given
  // to interval()), index 1 the newer, so that an interval's certificates at either end pose
  // nothing; chains_ poses the other offsets.
  struct FramePoses {
    std::vector<Similarity> joints[2];
    double tau[2];
  };
  std::vector<FramePoses> frames_;
  // The joints' world pivots (characters posed with similarities) at a piece's two ends, for the
  // motion bound's posed lever arms; pivots1_ is kept for the next piece when pivots_tau_ matches.
  void pivots_at(double tau, std::vector<std::vector<Eigen::Vector3d>>& out);
  std::vector<std::vector<Eigen::Vector3d>> pivots0_, pivots1_;
  double pivots_tau_ = std::numeric_limits<double>::quiet_NaN();
  SweepStats stats_;
};

}  // namespace ovoid::anim

namespace ovoid::anim {

struct PairSummary;
class NameOrder;

/// Continuous mode's report: merges what `sweep` found into the sampled summaries (sorted by
/// names; `time_of` gives a frame's time). Per pair, the meeting instants (the sweep's, and every
/// sampled meeting frame) form maximal intervals; an interval deeper than `tolerance` somewhere
/// (a sampled collision frame in it, or its deepest instant found) goes to the pair's collision
/// entry's `times`, the others — and a deep one that holds a sampled contact frame — to its
/// contact entry's. A pair met only between samples gets an entry with no frame intervals and
/// deepest_frame -1. Skin pairs (sampled only) get the seconds of their frames. Returns the pairs
/// left undecided, sorted by names.
std::vector<UndecidedPair> merge_sweep(SweepStage& sweep, const NameOrder& order, double tolerance,
                                       const std::function<double(int)>& time_of,
                                       std::vector<PairSummary>& collisions,
                                       std::vector<PairSummary>& contacts);

/// Discrete mode: each summary's times are its frame intervals' seconds, its deepest time the
/// deepest frame's.
void sampled_times(const std::function<double(int)>& time_of, std::vector<PairSummary>& pairs);

}  // namespace ovoid::anim
