// ovoid::anim pair filter — which pairs of a scene's ellipsoids are never checked, and why.
//
// Decided once per scene, before any frame is stepped, and listed in the report with the reason:
//   - same bone: two ellipsoids of one bone never move apart;
//   - parent-child: a bone and its nearest ancestor bone that carries an ellipsoid meet at their
//     joint in every pose;
//   - siblings at one joint, joint neighbourhood: for a character without body vertices (mocap:
//     the body model or the segment rig, generated or spelled out in the scene), the
//     human-body rules of anim/pair_policy.h (fingers and thumb of one hand, two bones starting
//     at one joint; pairs across a joint that any real body overlaps, by its table);
//   - overlapping in the rest pose: a pair of one character whose ellipsoids collide (certified
//     classify) in the rest pose would be reported at every frame;
//   - ignored by the scene: the scene file's `ignore` pairs.
// A character without animation (a static multi-object file) is checked as it stands: there only
// ellipsoids of one bone are skipped, since its one frame is its rest pose. Pairs of different
// characters are never skipped except by the scene's ignores.
#pragma once

#include <string>
#include <vector>

#include "anim/pose.h"
#include "anim/scene.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

enum class SkipReason : unsigned char {
  None,
  SameBone,
  ParentChild,
  Siblings,
  JointNeighbourhood,
  RestOverlap,
  Ignored,
  OnSkin  ///< a skin character's own bone pair, or one across two skinned characters: the skin
          ///< stage decides it
};

/// The reason as the report words it ("same bone", "parent-child", ...; "" for None).
const char* to_string(SkipReason reason);

struct SkippedPair {
  int a = -1, b = -1;  ///< scene ellipsoid indices, names[a] < names[b]
  std::string reason;  ///< to_string(SkipReason)
};

class PairFilter {
 public:
  /// Decides every pair of `ellipsoids` (scene order) of `scene`, whose rest-pose world
  /// ellipsoids are `rest` (ScenePoser::pose_rest) and report names `names`.
  /// `on_skin` (per character, may be empty): characters whose own bone pairs are decided on
  /// the skin (skin_stage.h) — those pairs of their bones' ellipsoids are left to the skin stage:
  /// neither checked here nor listed (SkipReason::OnSkin).
  PairFilter(const Scene& scene, const std::vector<SceneEllipsoid>& ellipsoids,
             const std::vector<Ellipsoid>& rest, const std::vector<std::string>& names,
             const std::vector<char>& on_skin = {});

  int size() const { return n_; }
  SkipReason reason(int i, int j) const { return table_[slot(i, j)]; }
  bool checked(int i, int j) const { return reason(i, j) == SkipReason::None; }
  /// Pairs not skipped (the brute-force pair count of one frame).
  long checked_pairs() const { return checked_; }
  /// The skipped pairs, each (a, b) with names[a] < names[b], sorted by names.
  const std::vector<SkippedPair>& skipped() const { return skipped_; }
  /// The index of pair (i, j), i != j, in [0, size()²): the same for (j, i).
  size_t slot(int i, int j) const {
    return i < j ? static_cast<size_t>(i) * n_ + j : static_cast<size_t>(j) * n_ + i;
  }

 private:
  int n_ = 0;
  std::vector<SkipReason> table_;
  std::vector<SkippedPair> skipped_;
  long checked_ = 0;
};

/// True when the character's clip keys any joint (a static file is checked as it stands).
bool is_animated(const SceneCharacter& ch);

/// The pair filter of a scene on its own (poses the rest pose): what check_scene skips.
PairFilter scene_pair_filter(const Scene& scene);

}  // namespace ovoid::anim
