// Injected errors for tests: drive a wrist to a target by two-bone inverse kinematics on the
// shoulder and elbow joints of a posed skeleton (issue 13: "drive a wrist into the torso by IK
// over some frames of a real clip: every injected frame must be caught").
//
// Analytic two-bone IK: with upper arm a = |E - S|, forearm b = |W - E| and d = |T - S| clamped
// to [|a - b|, a + b] (shrunk by 1e-6 relative so that the triangle exists), the elbow goes to
// E' = S + a (cos α u + sin α v), cos α = (a² + d² - b²) / (2 a d), u = (T - S) / d, v the unit
// part of the current elbow's offset from the line S–T orthogonal to u (the bend plane is kept).
// The shoulder's world rotation turns E - S onto E' - S, then the elbow's turns the new forearm
// onto T - E' (minimal rotations); local rotations follow from the parents' world rotations.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "anim/skeleton.h"

namespace ovoid::test {

/// Changes pose[shoulder] and pose[elbow] so that the world position of `wrist` reaches `target`
/// (world, file units) when reachable (else the nearest point along the line towards it).
/// Preconditions: shoulder is elbow's parent, elbow an ancestor of wrist, uniform joint scales.
inline void reach(const anim::Skeleton& skeleton, anim::Pose& pose, int shoulder, int elbow,
                  int wrist, const Eigen::Vector3d& target) {
  std::vector<anim::Similarity> w;
  anim::forward_kinematics_similarity(skeleton, pose, anim::Similarity{}, w);
  const Eigen::Vector3d s = w[shoulder].translation, e = w[elbow].translation,
                        x = w[wrist].translation;
  const double a = (e - s).norm(), b = (x - e).norm();
  const Eigen::Vector3d to = target - s;
  const double d = std::clamp(to.norm(), std::abs(a - b) * (1 + 1e-6), (a + b) * (1 - 1e-6));
  const Eigen::Vector3d u = to.normalized();
  Eigen::Vector3d v = (e - s) - (e - s).dot(u) * u;
  if (v.norm() < 1e-9 * a) v = u.unitOrthogonal();
  v.normalize();
  const double cos_alpha = std::clamp((a * a + d * d - b * b) / (2 * a * d), -1.0, 1.0);
  const Eigen::Vector3d elbow_at =
      s + a * (cos_alpha * u + std::sqrt(1 - cos_alpha * cos_alpha) * v);
  const Eigen::Quaterniond turn1 = Eigen::Quaterniond::FromTwoVectors(e - s, elbow_at - s);
  const Eigen::Vector3d wrist_after = elbow_at + turn1 * (x - e);
  const Eigen::Quaterniond turn2 =
      Eigen::Quaterniond::FromTwoVectors(wrist_after - elbow_at, s + d * u - elbow_at);
  const int parent = skeleton.joints[shoulder].parent;
  const Eigen::Quaterniond parent_world =
      parent >= 0 ? w[parent].rotation : Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond shoulder_world = turn1 * w[shoulder].rotation;
  pose[shoulder].rotation = (parent_world.conjugate() * shoulder_world).normalized();
  const Eigen::Quaterniond elbow_world = turn2 * turn1 * w[elbow].rotation;
  pose[elbow].rotation = (shoulder_world.conjugate() * elbow_world).normalized();
}

/// Turns `joint` (a minimal rotation of its world frame) so that its descendant `end` lands on
/// the line from the joint through `target`, at its own distance: aims a thigh so that its knee
/// meets the other knee. Precondition: uniform joint scales.
inline void aim(const anim::Skeleton& skeleton, anim::Pose& pose, int joint, int end,
                const Eigen::Vector3d& target) {
  std::vector<anim::Similarity> w;
  anim::forward_kinematics_similarity(skeleton, pose, anim::Similarity{}, w);
  const Eigen::Vector3d at = w[joint].translation;
  const Eigen::Quaterniond turn =
      Eigen::Quaterniond::FromTwoVectors(w[end].translation - at, target - at);
  const int parent = skeleton.joints[joint].parent;
  const Eigen::Quaterniond parent_world =
      parent >= 0 ? w[parent].rotation : Eigen::Quaterniond::Identity();
  pose[joint].rotation = (parent_world.conjugate() * turn * w[joint].rotation).normalized();
}

}  // namespace ovoid::test
