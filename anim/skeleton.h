// ovoid::anim::Skeleton — joints with names and parent indices, their rest pose, and forward
// kinematics.
//
// A skeleton is the node tree of a clip or character file flattened so that every joint's parent
// comes before it (parent index < own index; the roots have parent -1). Each joint carries its rest
// local transform (translation, rotation, scale relative to its parent, in file units); a pose is
// one local transform per joint, and forward_kinematics turns it into world transforms in a single
// pass over the joints (Jolt's SkeletonPose::CalculateJointMatrices is the model: one loop,
// parents first, asserted).
//
// Joint names are resolved to indices once, at load (find_joint); nothing looks a name up per
// frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ovoid::anim {

/// A local transform: x_parent = T + R (S ∘ x_local). R is a unit quaternion.
struct LocalTransform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

/// The affine matrix of a local transform.
Eigen::Affine3d to_affine(const LocalTransform& t);

struct Joint {
  std::string name;     ///< as written in the file (assimp's spelling)
  int parent = -1;      ///< index of the parent joint, < this joint's index; -1 for a root
  LocalTransform rest;  ///< rest (bind / offset) local transform, file units
};

struct Skeleton {
  std::vector<Joint> joints;

  int size() const { return static_cast<int>(joints.size()); }
  /// The index of the joint named exactly `name`, or nullopt.
  std::optional<int> find_joint(const std::string& name) const;
  /// The children of each joint, in index order.
  std::vector<std::vector<int>> children() const;
  /// True when `ancestor` is `joint` or one of its ancestors.
  bool is_ancestor(int ancestor, int joint) const;
};

/// Where a rigid (unskinned) mesh on joint `node` hangs in a skinned file: the nearest joint at or
/// above `node` whose name is a skin bone, and the node's rest transform relative to it (vertices
/// map by `to_owner` into the owner's frame). nullopt: no skin bone above (a mesh outside the
/// body). Used by import_character and import_skin alike, so both give a mesh the same owner.
struct RigidOwner {
  int joint = -1;
  Eigen::Affine3d to_owner = Eigen::Affine3d::Identity();
};
std::optional<RigidOwner> rigid_mesh_owner(const Skeleton& skeleton,
                                           const std::set<std::string>& skin_bones, int node);

/// One local transform per joint.
using Pose = std::vector<LocalTransform>;

/// The rest pose (every joint at its rest local transform).
Pose rest_pose(const Skeleton& skeleton);

/// World transforms of every joint: W_j = W_parent(j) · L_j (W of a root = root_transform · L).
/// Precondition (asserted): pose.size() == skeleton.size() and parents come first.
std::vector<Eigen::Affine3d> forward_kinematics(
    const Skeleton& skeleton, const Pose& pose,
    const Eigen::Affine3d& root_transform = Eigen::Affine3d::Identity());

/// A similarity transform x ↦ translation + scale · R(rotation) x (rotation a unit quaternion).
/// Joint transforms are of this kind whenever every joint's scale is uniform (mocap, most skins);
/// composing them costs a quaternion product instead of a 4x4 matrix product.
struct Similarity {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;

  Eigen::Affine3d affine() const;
};

/// True when the scale of `t` is uniform (its three factors equal within 1e-12 relative).
bool has_uniform_scale(const LocalTransform& t);

/// forward_kinematics for poses whose every local scale is uniform (has_uniform_scale): the
/// same world transforms as similarities. Writes into `world` (resized) so that a frame loop
/// allocates nothing. Precondition (asserted): parents come first.
void forward_kinematics_similarity(const Skeleton& skeleton, const Pose& pose,
                                   const Similarity& root, std::vector<Similarity>& world);

/// One step of forward_kinematics_similarity: the world similarity of a joint whose parent's is
/// `parent` and whose local transform is `local` (uniform scale). Every chain-by-chain poser
/// composes with it, so that its transforms are the whole pose's bit for bit.
inline Similarity compose(const Similarity& parent, const LocalTransform& local) {
  Similarity w;
  w.rotation = parent.rotation * local.rotation;
  w.translation = parent.translation + parent.scale * (parent.rotation * local.translation);
  w.scale = parent.scale * local.scale.x();
  return w;
}

}  // namespace ovoid::anim
