// ovoid::anim::check_scene — the frame loop of `ovoid check`, a loop over its stages.
//
// Once per scene: the pose stage (pose.h) numbers the scene's ellipsoids and poses the rest pose;
// the pair filter (pair_filter.h) decides which pairs are never checked, and why. Then for each
// frame k of the checked range (time t = start + k / fps, clamped to each clip):
//   1. pose (pose.h): sample every clip, forward kinematics with the placement, world ellipsoids;
//   2. broad phase: SweepAndPrune (core/broadphase.h) on the ellipsoids' boxes (grown by half the
//      clearance each when --clearance is given) → candidate pairs, minus the filtered ones;
//   3. narrow (narrow.h): the certified relation of each candidate, its contact when colliding,
//      near misses with a clearance;
//   4. sweep (sweep.h, not with --discrete): the ellipsoid pairs between frame k - 1 and k under
//      the clip's interpolation, certified (docs/continuous.md);
//   5. summary (summary.h): per pair the frame intervals and the deepest frame; per ellipsoid the
//      possible-tunnelling watch (continuous: only ellipsoids whose pairs stay sampled, on a
//      skin). At the end, continuous mode merges the sweep's times into the summaries.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "anim/limits.h"
#include "anim/narrow.h"
#include "anim/pair_filter.h"
#include "anim/scene.h"
#include "anim/skin_stage.h"
#include "anim/skin_sweep.h"
#include "anim/summary.h"
#include "anim/sweep.h"
#include "anim/tolerance.h"
#include "core/classify.h"
#include "core/contact.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// Candidate pairs in a frame from which CheckOptions::threads > 1 splits them among threads
/// (fewer cost less than waking the threads: about 0.3 us a pair on one thread here).
inline constexpr size_t kParallelPairs = 256;

/// One pair of one frame whose ellipsoids meet (overlap or touch), as check_scene classified it.
struct FrameContact {
  int a = -1, b = -1;  ///< indices into CheckResult::names, names[a] < names[b] (byte order)
  Relation relation = Relation::Overlapping;  ///< certified: Overlapping or Touching
  Contact contact{};                          ///< contact(world[a], world[b])
  bool collision = false;                     ///< deeper than the tolerance (else a contact)
};

struct CheckOptions {
  int first_frame = 0;     ///< 0-based, inclusive
  int last_frame = -1;     ///< inclusive; -1 = the last frame of the longest clip
  double fps = 0.0;        ///< 0: the scene's fps, else the first clip's own rate
  double clearance = 0.0;  ///< file units; > 0 enables near-miss reporting
  /// Answer every pair on the ellipsoids, also for characters with a skin (skin_stage.h).
  bool proxies = false;
  /// Sampled frames only (--discrete). Otherwise the ellipsoid pairs are also swept between
  /// consecutive frames under the clip's own interpolation (sweep.h), and a skinned character's
  /// own skin pairs through their bounding ellipsoids, confirmed on the skin (skin_sweep.h).
  bool discrete = false;
  /// File units: a penetration deeper than this is a collision, a shallower one or a touch a
  /// contact. < 0: the scene's default (tolerance.h).
  double tolerance = -1.0;
  /// The most work the check may do (limits.h, kMaxCheckWork: units of 1 a frame, 1 an
  /// ellipsoid posed, 1 a candidate pair): check_scene refuses at once a check whose estimate
  /// (frames x the rest pose's work a frame) is larger, and stops with an error at the frame where
  /// the work done passes it.
  double max_work = kMaxCheckWork;
  /// Threads for the candidate pairs of a frame (--jobs with one file): frames with at least
  /// kParallelPairs candidate pairs split them in equal parts, one a thread; the answers, the
  /// report and the counters are the same for any number (see check.cpp, ellipsoid_pairs).
  int threads = 1;
  /// Called every `progress_every` frames with (frames done, frames in range); may be empty.
  std::function<void(int, int)> progress;
  int progress_every = 1000;
  /// Called once per frame after posing, for --dump-joints / --dump-ellipsoids; may be empty.
  /// Arguments: frame number, joint world transforms per character, world ellipsoids (in the
  /// order of CheckResult::names).
  std::function<void(int, const std::vector<std::vector<Eigen::Affine3d>>&,
                     const std::vector<Ellipsoid>&)>
      observe;
  /// Called once per frame after classification with that frame's meeting pairs, sorted by
  /// (names[a], names[b]): exactly the pairs whose intervals in CheckResult::collisions (those
  /// with `collision`) or CheckResult::contacts contain the frame (for `ovoid render`, which
  /// draws what check reports). May be empty.
  std::function<void(int, const std::vector<FrameContact>&)> observe_contacts;
  /// Called once per frame after the skin stage (before observe_contacts) with every character
  /// answered on its skin: its deformed skin and each vertex's region name (for `ovoid render`,
  /// which draws the skin). Not called with `proxies` or without a skinned character. May be
  /// empty.
  std::function<void(int, const std::vector<SkinFrameView>&)> observe_skin;
};

struct CheckResult {
  std::string animation;           ///< the first character's animation (clip) name
  std::vector<std::string> names;  ///< every ellipsoid, in scene order
  int first_frame = 0, last_frame = -1;
  int frames = 0;       ///< frames checked (last - first + 1)
  int clip_frames = 0;  ///< frames of the longest clip at `fps`
  double fps = 0.0;
  double start_time = 0.0;  ///< seconds of frame 0
  std::string units;
  double tolerance = 0.0;                ///< file units (CheckOptions::tolerance or the default)
  std::string tolerance_origin;          ///< how the tolerance was chosen
  std::vector<PairSummary> collisions;   ///< frames deeper than the tolerance; sorted by names
  std::vector<PairSummary> contacts;     ///< frames touching or shallower; sorted likewise
  std::vector<PairSummary> near_misses;  ///< sorted likewise; empty without clearance
  std::vector<SkippedPair> skipped;      ///< sorted likewise
  std::vector<std::string> warnings;     ///< clip warnings, then undecided sweeps, tunnelling
  bool continuous = false;               ///< swept between frames (not --discrete)
  std::vector<UndecidedPair> undecided;  ///< continuous: pair times the sweep left undecided
  SweepStats sweep;                      ///< continuous: the sweep's counters
  SkinSweepStats skin_sweep;             ///< continuous: the skin sweep's (skin_sweep.h)
  long pairs_considered = 0;             ///< pairs not skipped (the brute-force count per frame)
  CheckStats stats;

  double time_of(int frame) const { return start_time + frame / fps; }
};

/// Checks `scene` over the frames in `options`. Throws InputError for a bad frame range or fps,
/// and for work beyond options.max_work (naming the figure and --max-work).
CheckResult check_scene(const Scene& scene, const CheckOptions& options);

/// The frame rate check_scene uses: `fps_option` when > 0, else the scene's, else its first
/// clip's. Throws InputError when the scene has no characters or no usable rate.
double check_frame_rate(const Scene& scene, double fps_option);

/// Frames of the scene's longest clip at `fps` (CheckResult::clip_frames). Throws InputError
/// naming the character when a clip has more frames at that rate than ovoid checks (10^8).
int check_clip_frames(const Scene& scene, double fps);

}  // namespace ovoid::anim
