// Small scenes built in code for the frame-loop stage tests: a character is a skeleton (joints
// with rest offsets), rig ellipsoids in joint frames, and optional rotation keys.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "anim/scene.h"

namespace ovoid::test {

class CharacterBuilder {
 public:
  explicit CharacterBuilder(const std::string& name) { c_.name = name; }

  /// Adds a joint; returns its index.
  int joint(const std::string& name, int parent, const Eigen::Vector3d& offset) {
    anim::Joint j;
    j.name = name;
    j.parent = parent;
    j.rest.translation = offset;
    c_.character.skeleton.joints.push_back(j);
    c_.character.is_bone.push_back(1);
    c_.character.is_end_site.push_back(0);
    c_.clip_data.tracks.emplace_back();
    return static_cast<int>(c_.character.skeleton.joints.size()) - 1;
  }

  /// Adds an ellipsoid on `joint`, centred at `center` in its frame, axis-aligned.
  CharacterBuilder& ellipsoid(const std::string& name, int joint, const Eigen::Vector3d& center,
                              const Eigen::Vector3d& radii) {
    c_.rig.ellipsoids.push_back({name, joint, center, Eigen::Quaterniond::Identity(), radii});
    return *this;
  }

  /// Rotation keys for `joint`: angle(k) about z at frames k = 0..frames-1 of `fps`.
  template <class Angle>
  CharacterBuilder& rotate_z(int joint, int frames, double fps, Angle angle) {
    anim::KeyTrack<Eigen::Quaterniond>& track = c_.clip_data.tracks[joint].rotation;
    for (int k = 0; k < frames; ++k) {
      track.times.push_back(k / fps);
      track.values.push_back(
          Eigen::Quaterniond(Eigen::AngleAxisd(angle(k), Eigen::Vector3d::UnitZ())));
    }
    c_.clip_data.fps = fps;
    c_.clip_data.duration = std::max(c_.clip_data.duration, (frames - 1) / fps);
    return *this;
  }

  /// Translation keys for `joint`: offset(k) at frames k = 0..frames-1 of `fps`.
  template <class Offset>
  CharacterBuilder& translate(int joint, int frames, double fps, Offset offset) {
    anim::KeyTrack<Eigen::Vector3d>& track = c_.clip_data.tracks[joint].translation;
    for (int k = 0; k < frames; ++k) {
      track.times.push_back(k / fps);
      track.values.push_back(offset(k));
    }
    c_.clip_data.fps = fps;
    c_.clip_data.duration = std::max(c_.clip_data.duration, (frames - 1) / fps);
    return *this;
  }

  anim::SceneCharacter build() const { return c_; }

 private:
  anim::SceneCharacter c_;
};

inline anim::Scene scene_of(std::vector<anim::SceneCharacter> characters) {
  anim::Scene scene;
  scene.path = "built";
  scene.characters = std::move(characters);
  return scene;
}

}  // namespace ovoid::test
