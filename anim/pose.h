// ovoid::anim pose stage — the scene's ellipsoids in the world at one instant.
//
// ScenePoser samples every character's clip at clip time start + k / fps (each clip's own start),
// runs forward kinematics with the character's placement (scene.h) and places each rig ellipsoid
// with its joint's world transform (rig.h world_ellipsoid). Characters whose every joint scale is
// uniform (rest pose and keys) are posed with similarities (rotation, translation, one scale: no
// matrix work per ellipsoid); the others with affine matrices, whose ellipsoid images come from an
// SVD. The result is the same ellipsoid either way up to rounding; the choice is made once per
// character.
//
// The scene's ellipsoids are numbered in scene order (characters in order, each rig's ellipsoids
// in order); every stage indexes them that way.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "anim/scene.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// One ellipsoid of a scene: its character, its index in that character's rig, its joint.
struct SceneEllipsoid {
  int character = -1;
  int ellipsoid = -1;
  int joint = -1;
};

/// The scene's ellipsoids in scene order. Throws InputError naming the scene when it has none or
/// more than the limits allow (anim/limits.h).
std::vector<SceneEllipsoid> scene_ellipsoids(const Scene& scene);

/// Report names of the scene's ellipsoids, in scene order (Scene::ellipsoid_name).
std::vector<std::string> scene_ellipsoid_names(const Scene& scene);

/// The byte order of the ellipsoids' names as ranks, so that ordering a pair by its names costs no
/// string comparison in the frame loop. Reports write every pair as (a, b) with name a < name b.
class NameOrder {
 public:
  explicit NameOrder(const std::vector<std::string>& names);
  int rank(int i) const { return rank_[i]; }
  /// (i, j) or (j, i), whichever puts the smaller name first.
  std::pair<int, int> ordered(int i, int j) const {
    return rank_[i] < rank_[j] ? std::make_pair(i, j) : std::make_pair(j, i);
  }
  /// Pair (a, b) before pair (c, d) in the reports' order (by names).
  bool pair_less(int a, int b, int c, int d) const {
    return rank_[a] != rank_[c] ? rank_[a] < rank_[c] : rank_[b] < rank_[d];
  }

 private:
  std::vector<int> rank_;
};

/// True when every joint scale of the character, rest and keys, is uniform (has_uniform_scale):
/// ScenePoser then poses it with similarities, and the sweep's bounds use that.
bool uniformly_scaled(const SceneCharacter& ch);

/// One character's joints posed at instants between frames, each up its own chain only, cached
/// per joint for the last instant it was asked at: a sweep places a few ellipsoids at each
/// instant, not the whole skeleton. The composition is forward_kinematics_similarity's for a
/// uniformly scaled character (uniformly_scaled) and forward_kinematics's otherwise, so each
/// transform is the whole pose's bit for bit.
class ChainPoser {
 public:
  ChainPoser() = default;
  /// `ch` must outlive the poser.
  explicit ChainPoser(const SceneCharacter& ch);
  /// Posed with similarities (similarity()), else with affine matrices (affine()).
  bool similar() const { return similar_; }
  /// Joint j's world similarity at offset tau from the clip's start; requires similar().
  const Similarity& similarity(int j, double tau);
  /// Joint j's world transform at offset tau from the clip's start; requires !similar().
  const Eigen::Affine3d& affine(int j, double tau);

 private:
  const SceneCharacter* ch_ = nullptr;
  bool similar_ = false;
  std::vector<double> tau_;        // per joint: the offset its transform is for
  std::vector<SlerpCache> slerp_;  // per joint: its rotation's last key segment
  std::vector<Similarity> similarities_;
  std::vector<Eigen::Affine3d> affines_;
};

class ScenePoser {
 public:
  /// Precondition: scene_ellipsoids(scene) succeeded. `scene` must outlive the poser.
  explicit ScenePoser(const Scene& scene);

  /// Poses the rest pose (every joint at its rest transform, placement applied). Frame -1 in
  /// error messages.
  void pose_rest();

  /// Poses frame k at `fps`: each clip sampled at its start + k / fps. With `want_joints`, the
  /// joint world transforms are kept for joints() (otherwise they may be stale). Throws
  /// InputError naming the scene, frame and ellipsoid when a world pose overflows.
  void pose_frame(int k, double fps, bool want_joints);

  /// World ellipsoids of the last pose, in scene order.
  const std::vector<Ellipsoid>& world() const { return world_; }
  /// Per ellipsoid: whether its world pose differs bit for bit from the previous pose's (true
  /// for every ellipsoid after the first pose).
  const std::vector<char>& changed() const { return changed_; }
  /// Joint world transforms per character of the last pose (see pose_frame's want_joints).
  const std::vector<std::vector<Eigen::Affine3d>>& joints() const { return joints_; }
  const std::vector<SceneEllipsoid>& ellipsoids() const { return ellipsoids_; }
  const std::vector<std::string>& names() const { return names_; }
  /// Per character posed with similarities: the joints' world similarities of the last pose
  /// (empty for the others).
  const std::vector<std::vector<Similarity>>& similarities() const { return similarities_; }

 private:
  void place(int frame);

  const Scene& scene_;
  std::vector<SceneEllipsoid> ellipsoids_;
  std::vector<std::string> names_;
  std::vector<char> similar_;      // per character: posed with similarities
  std::vector<Similarity> roots_;  // per character: the placement
  std::vector<Pose> poses_;        // per character: sampled local poses
  std::vector<std::vector<Similarity>> similarities_;
  std::vector<std::vector<Eigen::Affine3d>> joints_;
  std::vector<Ellipsoid> world_;
  std::vector<char> changed_;
  bool posed_ = false;
};

}  // namespace ovoid::anim
