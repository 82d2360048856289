// ovoid::anim skin stage — the narrow phase on the deformed skin, for characters that have one.
//
// A character with body vertices (a skinned mesh, or rigid meshes on nodes) is answered on its
// triangles (DESIGN.md, `ovoid check`: "for skinned characters the answer is the deformed
// skin's"): its own pairs of bones are decided by a SkinChecker (skin_check.h) — deformed skin,
// certified bounding ellipsoids that cull, exact triangle tests that confirm — and the pairs it
// never checks are its own (parent-child, mesh-adjacent, fingers of one hand, intersecting in
// the rest pose). Pairs across two skinned characters are decided on their two skins the same
// way (every region pair, culled by the two grown ellipsoids, confirmed on the triangles); pairs
// between a skinned character and one without a skin, and extra ellipsoids of the scene, stay
// with the ellipsoid narrow stage (narrow.h). `--proxies` turns the stage off: every pair is
// answered on the ellipsoids, as before.
//
// Names: a region is named by its bone, as the bone's ellipsoid is ("CHARACTER/BONE" with several
// characters); a region whose bone carries no ellipsoid (too few vertices to fit one) gets its
// name appended to the check's names.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "anim/pair_filter.h"
#include "anim/pose.h"
#include "anim/scene.h"

namespace ovoid::anim {

struct SkinChecker;

/// Counters of the skin stage over a check.
struct SkinStats {
  long region_pairs = 0;    ///< region pairs considered, summed over frames
  long culled = 0;          ///< of them, separated by their certified ellipsoids
  long confirmed = 0;       ///< of them, tested on the triangles
  long triangle_tests = 0;  ///< exact triangle–triangle tests
};

/// One region pair whose skin intersects at a frame.
struct SkinPairHit {
  int a = -1, b = -1;                               ///< name indices, names[a] < names[b]
  double depth = 0.0;                               ///< file units (skin_tree.h)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< world, file units
  /// Unit, from a's skin towards b's (skin_tree.h, SkinPairResult::normal); may be zero.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

/// One skinned character's deformed skin at a frame, as the skin stage checked it (for drawing:
/// `ovoid render`). Pointers into the stage, valid during the observer's call only.
struct SkinFrameView {
  int character = -1;                                          ///< index into Scene::characters
  const std::vector<Eigen::Vector3d>* positions = nullptr;     ///< world, file units, per vertex
  const std::vector<std::array<int, 3>>* triangles = nullptr;  ///< into positions
  /// Per vertex: the check's name index of its dominant bone's region (-1: in no triangle). A
  /// triangle is on the regions of its vertices' names (one, or two or three across a joint).
  const std::vector<int>* vertex_names = nullptr;
};

class SkinStage {
 public:
  /// Prepares the checkers (reads each skinned file's meshes again); appends the names of
  /// regions without an ellipsoid to `names`. With `proxies`, nothing is prepared.
  SkinStage(const Scene& scene, std::vector<std::string>& names, bool proxies);
  ~SkinStage();
  SkinStage(SkinStage&&) noexcept;

  /// Per character: its own bone pairs, and those with another such character, are decided on
  /// the skin.
  const std::vector<char>& on_skin() const { return on_skin_; }
  bool any() const;
  /// The skin's pairs never checked and the scene's ignores among the skin pairs, by names.
  std::vector<SkippedPair> skipped() const;
  /// Region pairs checked every frame.
  long checked_pairs() const;
  /// Frame k's intersecting region pairs, for the joint world transforms of every character.
  const std::vector<SkinPairHit>& check_frame(
      const std::vector<std::vector<Eigen::Affine3d>>& joints, SkinStats& stats);
  std::vector<std::string> warnings() const;
  /// Every character's skin as the last check_frame left it.
  std::vector<SkinFrameView> views() const;

 private:
  friend class SkinSweep;  // skin_sweep.h: the skin pairs between frames
  struct Character;
  /// A region pair across two skinned characters (indices into characters_ and their regions).
  struct CrossPair {
    int x = -1, rx = -1, y = -1, ry = -1;
  };
  std::vector<char> on_skin_;
  std::vector<Character> characters_;
  std::vector<CrossPair> cross_;
  std::vector<SkippedPair> cross_skipped_;
  std::vector<SkinPairHit> hits_;
};

}  // namespace ovoid::anim
