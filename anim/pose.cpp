#include "anim/pose.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "anim/limits.h"
#include "core/error.h"

namespace ovoid::anim {
namespace {

/// world_ellipsoid, with the scene, frame and ellipsoid named when the placed values are not
/// valid (a clip value or a placement so large that the world pose overflows).
template <class Transform>
Ellipsoid placed(const std::string& scene, int frame, const std::string& name,
                 const Transform& transform, const RigEllipsoid& local) {
  try {
    return world_ellipsoid(transform, local);
  } catch (const InputError& e) {
    const std::string where = frame < 0 ? "rest pose" : "frame " + std::to_string(frame);
    throw InputError(scene + ": " + where + ": ellipsoid '" + name + "': " + e.what() +
                     " (the clip's values or the scene's placement overflow)");
  }
}

bool same_pose(const Ellipsoid& p, const Ellipsoid& q) {
  return p.center() == q.center() && p.orientation().coeffs() == q.orientation().coeffs();
}

}  // namespace

bool uniformly_scaled(const SceneCharacter& ch) {
  for (const Joint& j : ch.character.skeleton.joints) {
    if (!has_uniform_scale(j.rest)) return false;
  }
  for (const JointTrack& t : ch.clip_data.tracks) {
    for (const Eigen::Vector3d& v : t.scale.values) {
      LocalTransform probe;
      probe.scale = v;
      if (!has_uniform_scale(probe)) return false;
    }
  }
  return true;
}

ChainPoser::ChainPoser(const SceneCharacter& ch) : ch_(&ch), similar_(uniformly_scaled(ch)) {
  const size_t joints = ch.character.skeleton.joints.size();
  tau_.assign(joints, std::numeric_limits<double>::quiet_NaN());
  slerp_.resize(joints);
  if (similar_) {
    similarities_.resize(joints);
  } else {
    affines_.resize(joints);
  }
}

const Similarity& ChainPoser::similarity(int j, double tau) {
  if (tau_[j] == tau) return similarities_[j];
  const int parent = ch_->character.skeleton.joints[j].parent;
  const Similarity p = parent < 0 ? ch_->placement_similarity() : similarity(parent, tau);
  similarities_[j] = compose(p, sample_joint(ch_->character.skeleton, ch_->clip_data, j,
                                             ch_->clip_data.start + tau, &slerp_[j]));
  tau_[j] = tau;
  return similarities_[j];
}

const Eigen::Affine3d& ChainPoser::affine(int j, double tau) {
  if (tau_[j] == tau) return affines_[j];
  const int parent = ch_->character.skeleton.joints[j].parent;
  const Eigen::Affine3d p = parent < 0 ? ch_->placement() : affine(parent, tau);
  affines_[j] = p * to_affine(sample_joint(ch_->character.skeleton, ch_->clip_data, j,
                                           ch_->clip_data.start + tau, &slerp_[j]));
  tau_[j] = tau;
  return affines_[j];
}

std::vector<SceneEllipsoid> scene_ellipsoids(const Scene& scene) {
  std::vector<SceneEllipsoid> out;
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    const Rig& rig = scene.characters[c].rig;
    if (rig.ellipsoids.size() > static_cast<size_t>(kMaxCharacterEllipsoids)) {
      throw InputError(scene.path + ": character '" + scene.characters[c].name +
                       "': " + std::to_string(rig.ellipsoids.size()) +
                       " ellipsoids, more than ovoid checks on one character (" +
                       std::to_string(kMaxCharacterEllipsoids) + ")");
    }
    for (int e = 0; e < static_cast<int>(rig.ellipsoids.size()); ++e) {
      out.push_back({c, e, rig.ellipsoids[e].joint});
    }
  }
  if (out.size() > static_cast<size_t>(kMaxSceneEllipsoids)) {
    throw InputError(scene.path + ": " + std::to_string(out.size()) +
                     " ellipsoids, more than ovoid checks in one scene (" +
                     std::to_string(kMaxSceneEllipsoids) +
                     "): every pair is classified once in the rest pose");
  }
  if (out.empty()) {
    throw InputError(scene.path +
                     ": no ellipsoids to check (no skin, no meshes, no animated joints, no "
                     "ellipsoids in the scene)");
  }
  return out;
}

std::vector<std::string> scene_ellipsoid_names(const Scene& scene) {
  std::vector<std::string> names;
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    for (int e = 0; e < static_cast<int>(scene.characters[c].rig.ellipsoids.size()); ++e) {
      names.push_back(scene.ellipsoid_name(c, e));
    }
  }
  return names;
}

NameOrder::NameOrder(const std::vector<std::string>& names) : rank_(names.size()) {
  std::vector<int> by_name(names.size());
  std::iota(by_name.begin(), by_name.end(), 0);
  std::sort(by_name.begin(), by_name.end(), [&](int i, int j) { return names[i] < names[j]; });
  for (size_t r = 0; r < by_name.size(); ++r) rank_[by_name[r]] = static_cast<int>(r);
}

ScenePoser::ScenePoser(const Scene& scene)
    : scene_(scene), ellipsoids_(scene_ellipsoids(scene)), names_(scene_ellipsoid_names(scene)) {
  const size_t characters = scene.characters.size();
  similar_.resize(characters);
  roots_.resize(characters);
  poses_.resize(characters);
  similarities_.resize(characters);
  joints_.resize(characters);
  for (size_t c = 0; c < characters; ++c) {
    const SceneCharacter& ch = scene.characters[c];
    similar_[c] = uniformly_scaled(ch);
    roots_[c] = ch.placement_similarity();
  }
  changed_.assign(ellipsoids_.size(), 1);
}

void ScenePoser::pose_rest() {
  for (size_t c = 0; c < scene_.characters.size(); ++c) {
    const SceneCharacter& ch = scene_.characters[c];
    joints_[c] =
        forward_kinematics(ch.character.skeleton, rest_pose(ch.character.skeleton), ch.placement());
  }
  std::vector<Ellipsoid> world;
  world.reserve(ellipsoids_.size());
  for (size_t i = 0; i < ellipsoids_.size(); ++i) {
    const SceneEllipsoid& b = ellipsoids_[i];
    world.push_back(placed(scene_.path, -1, names_[i], joints_[b.character][b.joint],
                           scene_.characters[b.character].rig.ellipsoids[b.ellipsoid]));
  }
  for (size_t i = 0; i < world.size(); ++i) {
    changed_[i] = !posed_ || !same_pose(world[i], world_[i]);
  }
  world_ = std::move(world);
  posed_ = true;
}

void ScenePoser::pose_frame(int k, double fps, bool want_joints) {
  for (size_t c = 0; c < scene_.characters.size(); ++c) {
    const SceneCharacter& ch = scene_.characters[c];
    sample_into(ch.character.skeleton, ch.clip_data, ch.clip_data.start + k / fps, poses_[c]);
    if (similar_[c]) {
      forward_kinematics_similarity(ch.character.skeleton, poses_[c], roots_[c], similarities_[c]);
      if (want_joints) {
        joints_[c].resize(similarities_[c].size());
        for (size_t j = 0; j < similarities_[c].size(); ++j)
          joints_[c][j] = similarities_[c][j].affine();
      }
    } else {
      joints_[c] = forward_kinematics(ch.character.skeleton, poses_[c], ch.placement());
    }
  }
  place(k);
}

void ScenePoser::place(int frame) {
  for (size_t i = 0; i < ellipsoids_.size(); ++i) {
    const SceneEllipsoid& b = ellipsoids_[i];
    const RigEllipsoid& local = scene_.characters[b.character].rig.ellipsoids[b.ellipsoid];
    const Ellipsoid e =
        similar_[b.character]
            ? placed(scene_.path, frame, names_[i], similarities_[b.character][b.joint], local)
            : placed(scene_.path, frame, names_[i], joints_[b.character][b.joint], local);
    if (i < world_.size()) {
      changed_[i] = !posed_ || !same_pose(e, world_[i]);
      world_[i] = e;
    } else {
      changed_[i] = 1;
      world_.push_back(e);
    }
  }
  posed_ = true;
}

}  // namespace ovoid::anim
