#include "anim/skeleton.h"

#include <cassert>
#include <cmath>

namespace ovoid::anim {

Eigen::Affine3d to_affine(const LocalTransform& t) {
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.linear() = t.rotation.toRotationMatrix() * t.scale.asDiagonal();
  m.translation() = t.translation;
  return m;
}

std::optional<RigidOwner> rigid_mesh_owner(const Skeleton& skeleton,
                                           const std::set<std::string>& skin_bones, int node) {
  RigidOwner owner;
  for (int a = node; a >= 0; a = skeleton.joints[a].parent) {
    if (skin_bones.count(skeleton.joints[a].name)) {
      owner.joint = a;
      return owner;
    }
    owner.to_owner = to_affine(skeleton.joints[a].rest) * owner.to_owner;
  }
  return std::nullopt;
}

std::optional<int> Skeleton::find_joint(const std::string& name) const {
  for (int i = 0; i < size(); ++i) {
    if (joints[i].name == name) return i;
  }
  return std::nullopt;
}

std::vector<std::vector<int>> Skeleton::children() const {
  std::vector<std::vector<int>> result(joints.size());
  for (int i = 0; i < size(); ++i) {
    if (joints[i].parent >= 0) result[joints[i].parent].push_back(i);
  }
  return result;
}

bool Skeleton::is_ancestor(int ancestor, int joint) const {
  for (int j = joint; j >= 0; j = joints[j].parent) {
    if (j == ancestor) return true;
  }
  return false;
}

Pose rest_pose(const Skeleton& skeleton) {
  Pose pose;
  pose.reserve(skeleton.joints.size());
  for (const Joint& j : skeleton.joints) pose.push_back(j.rest);
  return pose;
}

std::vector<Eigen::Affine3d> forward_kinematics(const Skeleton& skeleton, const Pose& pose,
                                                const Eigen::Affine3d& root_transform) {
  assert(pose.size() == skeleton.joints.size());
  std::vector<Eigen::Affine3d> world(skeleton.joints.size());
  for (int i = 0; i < skeleton.size(); ++i) {
    const int parent = skeleton.joints[i].parent;
    assert(parent < i && "parents come first");
    const Eigen::Affine3d local = to_affine(pose[i]);
    world[i] = (parent < 0 ? root_transform : world[parent]) * local;
  }
  return world;
}

Eigen::Affine3d Similarity::affine() const {
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.linear() = rotation.toRotationMatrix() * scale;
  m.translation() = translation;
  return m;
}

bool has_uniform_scale(const LocalTransform& t) {
  const double s = t.scale.x();
  return std::abs(t.scale.y() - s) <= 1e-12 * std::abs(s) &&
         std::abs(t.scale.z() - s) <= 1e-12 * std::abs(s) && s > 0;
}

void forward_kinematics_similarity(const Skeleton& skeleton, const Pose& pose,
                                   const Similarity& root, std::vector<Similarity>& world) {
  assert(pose.size() == skeleton.joints.size());
  world.resize(skeleton.joints.size());
  for (int i = 0; i < skeleton.size(); ++i) {
    const int parent = skeleton.joints[i].parent;
    assert(parent < i && "parents come first");
    world[i] = compose(parent < 0 ? root : world[parent], pose[i]);
  }
}

}  // namespace ovoid::anim
