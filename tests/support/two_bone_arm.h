// The two-bone arm of the frame-loop and sweep tests (tests/anim/check_test.cpp,
// tests/anim/sweep_test.cpp), whose collisions with the torso have closed-form answers.
//
// A torso ellipsoid with radii D = (3, 6, 2) at the origin; a shoulder at (4, 5, 0); upper arm 3
// long down to the elbow, forearm 3 long. At each key the shoulder turns the arm inward by φ about
// z (rotation Rz(-φ)) and the elbow turns back by Rz(+φ), so the forearm stays vertical: its
// ellipsoid, radii k·D with axes aligned with the torso's, is the torso scaled by k and moved to
// c(φ) = (4 - 3 sin φ, 3.5 - 3 cos φ, 0).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "anim/scene.h"

namespace ovoid::test {

/// A key of the arm: at `time` (s) the shoulder's rotation is Rz(-angle), the elbow's Rz(+angle).
struct ArmKey {
  double time, angle;
};

/// The arm as a one-character scene ("arm"): joints Torso, Shoulder, Elbow, EndSite_Elbow;
/// ellipsoids Torso, UpperArm and ForeArm (the torso's scaled by `forearm_scale`); a clip of
/// `keys` at `fps`, `duration` s long; the character placed by `translation` and `rotation`.
inline anim::Scene two_bone_arm(
    double fps, double duration, const std::vector<ArmKey>& keys, double forearm_scale,
    const Eigen::Vector3d& translation = Eigen::Vector3d::Zero(),
    const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity()) {
  using namespace anim;
  SceneCharacter c;
  c.name = "arm";
  c.translation = translation;
  c.rotation = rotation;
  Skeleton& s = c.character.skeleton;
  auto add = [&](const std::string& name, int parent, const Eigen::Vector3d& offset) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.rest.translation = offset;
    s.joints.push_back(j);
  };
  add("Torso", -1, {0, 0, 0});
  add("Shoulder", 0, {4, 5, 0});
  add("Elbow", 1, {0, -3, 0});
  add("EndSite_Elbow", 2, {0, -3, 0});
  c.character.is_bone = {1, 1, 1, 0};
  c.character.is_end_site = {0, 0, 0, 1};
  Clip& clip = c.clip_data;
  clip.fps = fps;
  clip.duration = duration;
  clip.tracks.resize(4);
  for (const ArmKey& key : keys) {
    clip.tracks[1].rotation.times.push_back(key.time);
    clip.tracks[1].rotation.values.push_back(
        Eigen::Quaterniond(Eigen::AngleAxisd(-key.angle, Eigen::Vector3d::UnitZ())));
    clip.tracks[2].rotation.times.push_back(key.time);
    clip.tracks[2].rotation.values.push_back(
        Eigen::Quaterniond(Eigen::AngleAxisd(key.angle, Eigen::Vector3d::UnitZ())));
  }
  RigEllipsoid torso{"Torso", 0, {0, 0, 0}, Eigen::Quaterniond::Identity(), {3, 6, 2}};
  RigEllipsoid upper{"UpperArm", 1, {0, -1.5, 0}, Eigen::Quaterniond::Identity(), {0.2, 1.6, 0.2}};
  RigEllipsoid fore{"ForeArm",
                    2,
                    {0, -1.5, 0},
                    Eigen::Quaterniond::Identity(),
                    forearm_scale * Eigen::Vector3d(3, 6, 2)};
  c.rig.ellipsoids = {torso, upper, fore};
  Scene scene;
  scene.path = "arm";
  scene.characters.push_back(c);
  return scene;
}

}  // namespace ovoid::test
