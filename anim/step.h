// ovoid::anim::check_scene — the frame loop of `ovoid check`.
//
// For each frame k of the checked range (time t = start + k / fps, clamped to each clip):
//   1. sample every character's clip, forward kinematics with its placement → joint world
//      transforms → world ellipsoids (rig.h);
//   2. broad phase: SweepAndPrune (core/broadphase.h) on the ellipsoids' boxes (grown by half the
//      clearance each when --clearance is given) → candidate pairs;
//   3. drop the pairs the scene never needs (decided once, before the loop, and listed in the
//      result with their reason): ellipsoids on the same bone; parent–child bones (the nearest
//      ancestor bone that carries an ellipsoid); pairs of one character that collide in its rest
//      pose; the scene's ignores;
//   4. ovoid::classify (certified) each remaining candidate, reusing the previous frame's answer
//      when neither ellipsoid's world pose changed bit for bit since then (not "the relative pose
//      did not change": a relative pose computed in floating point is almost never bit-identical
//      across frames once both bones move, and comparing it with a tolerance would give up the
//      certified answer; still limbs, frozen channels and held frames do reuse); for colliding
//      pairs (overlapping or touching) ovoid::contact gives the scale s, depth and contact point;
//   5. with a clearance D > 0, a separated candidate whose ellipsoids, each grown to contain its
//      D/2-neighbourhood (radii × (1 + D / (2 r_min)), a conservative superset), collide is a near
//      miss: no pair closer than D is missed, and some up to a little farther may be listed.
// Per pair the result keeps the colliding frame intervals, the deepest frame (least s), its depth
// and contact point; per ellipsoid it watches for possible tunnelling (the centre moving more than
// the ellipsoid's smallest diameter between two consecutive frames).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "anim/scene.h"
#include "core/classify.h"
#include "core/contact.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// One colliding pair (overlapping or touching) of one frame, as check_scene classified it.
struct FrameContact {
  int a = -1, b = -1;  ///< indices into CheckResult::names, names[a] < names[b] (byte order)
  Relation relation = Relation::Overlapping;  ///< certified: Overlapping or Touching
  Contact contact{};                          ///< contact(world[a], world[b])
};

struct CheckOptions {
  int first_frame = 0;     ///< 0-based, inclusive
  int last_frame = -1;     ///< inclusive; -1 = the last frame of the longest clip
  double fps = 0.0;        ///< 0: the scene's fps, else the first clip's own rate
  double clearance = 0.0;  ///< file units; > 0 enables near-miss reporting
  /// Called every `progress_every` frames with (frames done, frames in range); may be empty.
  std::function<void(int, int)> progress;
  int progress_every = 1000;
  /// Called once per frame after posing, for --dump-joints / --dump-ellipsoids; may be empty.
  /// Arguments: frame number, joint world transforms per character, world ellipsoids (in the
  /// order of CheckResult::names).
  std::function<void(int, const std::vector<std::vector<Eigen::Affine3d>>&,
                     const std::vector<Ellipsoid>&)>
      observe;
  /// Called once per frame after classification with that frame's colliding pairs, sorted by
  /// (names[a], names[b]): exactly the pairs whose intervals in CheckResult::collisions contain
  /// the frame (for `ovoid render`, which draws what check reports). May be empty.
  std::function<void(int, const std::vector<FrameContact>&)> observe_contacts;
};

/// What happened to one pair over the checked frames.
struct PairSummary {
  int a = -1, b = -1;  ///< indices into CheckResult::names, names[a] < names[b] (byte order)
  std::vector<std::pair<int, int>> intervals;  ///< inclusive frame intervals, ascending
  int frames = 0;                              ///< frames in the intervals
  int deepest_frame = -1;  ///< collisions: least s; near misses: the closest frame
  double min_scale = 0.0;  ///< the Perram–Wertheim s there (dimensionless)
  double max_depth = 0.0;  ///< collisions: depth there, file units; near misses: the gap
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< contact point there, world, file units
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< from a towards b
};

struct SkippedPair {
  int a = -1, b = -1;  ///< names[a] < names[b]
  std::string reason;  ///< "same bone", "parent-child", "overlapping in the rest pose",
                       ///< "ignored by the scene"
};

struct CheckStats {
  long candidate_pairs = 0;                      ///< broad-phase pairs summed over frames
  long classified = 0;                           ///< classify calls
  long reused = 0;                               ///< answers reused from the previous frame
  long contacts = 0;                             ///< contact-function calls
  std::array<long, kDeciderCount> decided_by{};  ///< classify calls per deciding level
  double seconds = 0.0;                          ///< wall time of the loop (posing to summaries)
};

struct CheckResult {
  std::vector<std::string> names;  ///< every ellipsoid, in scene order
  int first_frame = 0, last_frame = -1;
  int frames = 0;       ///< frames checked (last - first + 1)
  int clip_frames = 0;  ///< frames of the longest clip at `fps`
  double fps = 0.0;
  double start_time = 0.0;  ///< seconds of frame 0
  std::string units;
  std::vector<PairSummary> collisions;   ///< sorted by (names[a], names[b])
  std::vector<PairSummary> near_misses;  ///< sorted likewise; empty without clearance
  std::vector<SkippedPair> skipped;      ///< sorted likewise
  std::vector<std::string> warnings;     ///< clip warnings, then tunnelling
  long pairs_considered = 0;             ///< pairs not skipped (the brute-force count per frame)
  CheckStats stats;

  double time_of(int frame) const { return start_time + frame / fps; }
};

/// Checks `scene` over the frames in `options`. Throws InputError for a bad frame range or fps.
CheckResult check_scene(const Scene& scene, const CheckOptions& options);

/// The frame rate check_scene uses: `fps_option` when > 0, else the scene's, else its first
/// clip's. Throws InputError when the scene has no characters or no usable rate.
double check_frame_rate(const Scene& scene, double fps_option);

/// Frames of the scene's longest clip at `fps` (CheckResult::clip_frames). Throws InputError
/// naming the character when a clip has more frames at that rate than ovoid checks (10^8).
int check_clip_frames(const Scene& scene, double fps);

}  // namespace ovoid::anim
