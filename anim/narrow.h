// ovoid::anim narrow stage — the certified answer for one candidate pair at one frame.
//
// For a candidate pair (a, b) of the broad phase (a before b by name):
//   1. ovoid::classify (certified) the two world ellipsoids — unless the pair's answer of the
//      previous frame can be reused, which is the case exactly when neither ellipsoid's world
//      pose changed bit for bit since then. Not "the relative pose did not change": a relative
//      pose computed in floating point is almost never bit-identical across frames once both
//      bones move, and comparing it with a tolerance would give up the certified answer; still
//      limbs, frozen channels and held frames do reuse.
//   2. Colliding pairs (overlapping or touching) get ovoid::contact: the Perram–Wertheim scale s,
//      depth (file units) and contact point.
//   3. With a clearance D > 0, a separated pair whose ellipsoids, each grown to contain its
//      D/2-neighbourhood (radii × (1 + D / (2 r_min)), a conservative superset), collide is a near
//      miss: no pair closer than D is missed, and some up to a little farther may be listed.
#pragma once

#include <array>
#include <vector>

#include "anim/skin_stage.h"
#include "core/classify.h"
#include "core/contact.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// Counters of the narrow stage over a check.
struct CheckStats {
  long candidate_pairs = 0;                      ///< broad-phase pairs summed over frames
  long classified = 0;                           ///< classify calls
  long reused = 0;                               ///< answers reused from the previous frame
  long contacts = 0;                             ///< pairs given a contact (solved or known)
  long contacts_known = 0;                       ///< of those, taken from the sweep's
  std::array<long, kDeciderCount> decided_by{};  ///< classify calls per deciding level
  double seconds = 0.0;                          ///< wall time of the loop (posing to summaries)
  SkinStats skin;                                ///< the skin stage's counters (skin_stage.h)
};

/// One pair's answer at one frame.
struct PairAnswer {
  int frame = -2;  ///< the frame it is for (-2: none yet)
  Relation relation = Relation::Separated;
  bool near = false;  ///< separated, but closer than the clearance (conservative)
  Contact contact{};  ///< contact(world[a], world[b]) when colliding or near, a before b by name
  bool colliding() const { return collides(relation); }
};

/// The ellipsoid grown to contain its neighbourhood of radius delta: radii × (1 + delta / r_min).
/// Its support exceeds the original's by |D Rᵀ n| delta / r_min >= delta in every direction n.
Ellipsoid grown(const Ellipsoid& e, double delta);

class NarrowPhase {
 public:
  /// `pairs`: the size of the pair index space (PairFilter::slot); `clearance` in file units (0:
  /// no near misses).
  NarrowPhase(size_t pairs, double clearance);

  /// The answer for candidate pair (a, b), a before b by name, whose index is `slot`, at frame
  /// k, for the world ellipsoids `world` of which `changed` says which moved since frame k - 1.
  /// `known`, when given, is contact(world[a], world[b]) already solved (the sweep's at frame k,
  /// SweepStage::frame_contact): taken instead of solving it again.
  const PairAnswer& answer(size_t slot, int k, int a, int b, const std::vector<Ellipsoid>& world,
                           const std::vector<char>& changed, CheckStats& stats,
                           const Contact* known = nullptr);
  /// The answer last computed for `slot` (by answer()).
  const PairAnswer& cached(size_t slot) const { return entries_[index_[slot]]; }
  /// Makes the cache entry of `slot`: answer() makes it when missing, which must not happen in
  /// two threads at once, so answering in parallel prepares every slot first. A returned answer
  /// stays valid until the next answer() or prepare() that makes an entry.
  void prepare(size_t slot);

 private:
  // Per slot an index into entries_ (-1: never a candidate), so that the pair index space costs
  // 4 bytes a pair, not a PairAnswer: a scene's n ellipsoids have n² slots, its candidates far
  // fewer.
  std::vector<int> index_;
  std::vector<PairAnswer> entries_;
  double half_clearance_ = 0.0;
};

}  // namespace ovoid::anim
