#include "anim/pair_policy.h"

#include <algorithm>
#include <utility>

namespace ovoid::anim {
namespace {

using P = BodyPart;

/// The joint neighbourhoods: part pairs that overlap in every real body where their segments
/// meet (tissue that is compressed or folds there, not an animation error). Unordered.
///   trunk     pelvis, abdomen (spine), chest with each other (one trunk), the hip-side bones
///   hip       pelvis / abdomen / hip-side bone vs thigh (the buttock and the groin fold)
///   shoulder  chest / spine vs clavicle and upper arm (axilla, pectorals, deltoid),
///             clavicle vs clavicle (two collars at the sternum)
///   neck      neck vs chest / spine / clavicle (trapezius), neck vs head
///   elbow, knee, ankle, wrist  the two segments, and the digits with the forearm (wrist
///             flexion brings the thumb onto the radius)
///   hand      hand, fingers and thumb with each other
///   foot      shin vs toe (the ankle's front in dorsiflexion), foot vs toe
///   head      eyes with the head and each other
constexpr std::pair<P, P> kNeighbourhood[] = {
    {P::Pelvis, P::Pelvis},     {P::Pelvis, P::Spine},      {P::Pelvis, P::Chest},
    {P::Spine, P::Spine},       {P::Spine, P::Chest},       {P::Chest, P::Chest},
    {P::PelvisSide, P::Pelvis}, {P::PelvisSide, P::Spine},  {P::PelvisSide, P::PelvisSide},
    {P::PelvisSide, P::Thigh},  {P::Pelvis, P::Thigh},      {P::Spine, P::Thigh},
    {P::Chest, P::Clavicle},    {P::Chest, P::UpperArm},    {P::Spine, P::Clavicle},
    {P::Spine, P::UpperArm},    {P::Clavicle, P::Clavicle}, {P::Clavicle, P::UpperArm},
    {P::Neck, P::Chest},        {P::Neck, P::Spine},        {P::Neck, P::Clavicle},
    {P::Neck, P::Neck},         {P::Neck, P::Head},         {P::UpperArm, P::ForeArm},
    {P::ForeArm, P::ForeArm},   {P::ForeArm, P::Hand},      {P::ForeArm, P::Finger},
    {P::ForeArm, P::Thumb},     {P::Hand, P::Hand},         {P::Hand, P::Finger},
    {P::Hand, P::Thumb},        {P::Finger, P::Finger},     {P::Finger, P::Thumb},
    {P::Thumb, P::Thumb},       {P::Thigh, P::Shin},        {P::Shin, P::Shin},
    {P::Shin, P::Foot},         {P::Shin, P::Toe},          {P::Foot, P::Toe},
    {P::Head, P::Eye},          {P::Eye, P::Eye},
};

bool is_digit(BodyPart p) {
  return p == BodyPart::Finger || p == BodyPart::Thumb;
}

}  // namespace

const char* to_string(PairRule rule) {
  switch (rule) {
    case PairRule::Checked:
      return "";
    case PairRule::SameBone:
      return "same bone";
    case PairRule::ParentChild:
      return "parent-child";
    case PairRule::Siblings:
      return "siblings at one joint";
    case PairRule::JointNeighbourhood:
      return "joint neighbourhood";
  }
  return "";
}

bool in_joint_neighbourhood(BodyPart p, BodyPart q) {
  for (const auto& [a, b] : kNeighbourhood) {
    if ((a == p && b == q) || (a == q && b == p)) return true;
  }
  return false;
}

BodyPart ellipsoid_part(const Skeleton& skeleton, const RigEllipsoid& e) {
  if (e.part != BodyPart::Other) return e.part;
  std::string child;
  for (const Joint& j : skeleton.joints) {
    if (j.parent == e.joint) {
      child = j.name;
      break;
    }
  }
  return body_part(skeleton.joints[e.joint].name, child);
}

namespace {

/// Links between two carriers: up to the common carrier ancestor.
int carrier_links(const std::vector<int>& up, int a, int b) {
  std::vector<int> path_a;
  for (int x = a; x >= 0; x = up[x]) path_a.push_back(x);
  int steps_b = 0;
  for (int y = b; y >= 0; y = up[y], ++steps_b) {
    const auto it = std::find(path_a.begin(), path_a.end(), y);
    if (it != path_a.end()) return static_cast<int>(it - path_a.begin()) + steps_b;
  }
  return 1 << 20;  // different roots
}

/// The body part of every joint, named with its first child.
std::vector<BodyPart> joint_parts(const Skeleton& skeleton) {
  std::vector<BodyPart> joint_part(skeleton.joints.size(), BodyPart::Other);
  for (int j = 0; j < skeleton.size(); ++j) {
    std::string child;
    for (const Joint& k : skeleton.joints) {
      if (k.parent == j) {
        child = k.name;
        break;
      }
    }
    joint_part[j] = body_part(skeleton.joints[j].name, child);
  }
  return joint_part;
}

/// The hand of a digit: its topmost ancestor in the run of hand joints above it (CMU's
/// LFingers hangs from lhand, LThumb from LeftWrist: both are LeftWrist's). -1: none.
int hand_of(const Skeleton& skeleton, const std::vector<BodyPart>& joint_part, int joint) {
  int hand = -1;
  for (int p = skeleton.joints[joint].parent; p >= 0; p = skeleton.joints[p].parent) {
    if (joint_part[p] == BodyPart::Hand) {
      hand = p;
    } else if (hand >= 0 || !is_digit(joint_part[p])) {
      break;
    }
  }
  return hand;
}

/// What the rule of a pair of ellipsoids depends on, computed once per rig.
struct PairRuleInputs {
  std::vector<int> up;                 // carrier_parents
  std::vector<Eigen::Affine3d> world;  // the rest pose
  double near;                         // siblings at most this far apart share a joint
  std::vector<BodyPart> part;          // of each ellipsoid
  std::vector<BodyPart> joint_part;    // of each joint
};

/// The rule of ellipsoids i and k (i != k): the first of same bone, parent-child, siblings at
/// one joint and joint neighbourhood that applies, else checked.
PairRule pair_rule(const Skeleton& skeleton, const Rig& rig, const PairRuleInputs& in, int i,
                   int k) {
  const std::vector<int>& up = in.up;
  const int a = rig.ellipsoids[i].joint, b = rig.ellipsoids[k].joint;
  if (a == b) return PairRule::SameBone;
  if (up[a] == b || up[b] == a) return PairRule::ParentChild;
  if ((is_digit(in.part[i]) && is_digit(in.part[k]) && hand_of(skeleton, in.joint_part, a) >= 0 &&
       hand_of(skeleton, in.joint_part, a) == hand_of(skeleton, in.joint_part, b)) ||
      (up[a] >= 0 && up[a] == up[b] &&
       (in.world[a].translation() - in.world[b].translation()).norm() <= in.near)) {
    return PairRule::Siblings;
  }
  if (in_joint_neighbourhood(in.part[i], in.part[k]) && carrier_links(up, a, b) <= 2) {
    return PairRule::JointNeighbourhood;
  }
  return PairRule::Checked;
}

}  // namespace

std::vector<int> carrier_parents(const Skeleton& skeleton, const Rig& rig) {
  std::vector<char> carries(skeleton.joints.size(), 0);
  for (const RigEllipsoid& e : rig.ellipsoids) carries[e.joint] = 1;
  std::vector<int> up(skeleton.joints.size(), -1);
  for (int j = 0; j < skeleton.size(); ++j) {
    for (int p = skeleton.joints[j].parent; p >= 0; p = skeleton.joints[p].parent) {
      if (carries[p]) {
        up[j] = p;
        break;
      }
    }
  }
  return up;
}

PairPolicy pair_policy(const Character& character, const Rig& rig) {
  const Skeleton& skeleton = character.skeleton;
  const int n = static_cast<int>(rig.ellipsoids.size());
  PairPolicy policy;
  policy.size = n;
  policy.rules.assign(static_cast<size_t>(n) * n, PairRule::Checked);

  PairRuleInputs in;
  in.up = carrier_parents(skeleton, rig);
  in.world = forward_kinematics(skeleton, rest_pose(skeleton));
  in.near = kSiblingJointFraction * character_size(character);
  in.part.resize(n);
  for (int i = 0; i < n; ++i) in.part[i] = ellipsoid_part(skeleton, rig.ellipsoids[i]);
  in.joint_part = joint_parts(skeleton);

  for (int i = 0; i < n; ++i) {
    policy.rules[static_cast<size_t>(i) * n + i] = PairRule::SameBone;
    for (int k = i + 1; k < n; ++k) {
      const PairRule rule = pair_rule(skeleton, rig, in, i, k);
      policy.rules[static_cast<size_t>(i) * n + k] = rule;
      policy.rules[static_cast<size_t>(k) * n + i] = rule;
    }
  }
  return policy;
}

bool matches(const std::string& pattern, const std::string& name) {
  // Iterative glob with one backtrack point (the last '*'): linear in practice, O(p·n) at worst.
  size_t p = 0, s = 0, star = std::string::npos, mark = 0;
  while (s < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[s])) {
      ++p, ++s;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = s;
    } else if (star != std::string::npos) {
      p = star + 1;
      s = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool pair_matches(const PairPattern& pattern, const std::string& x, const std::string& y) {
  if (pattern.second.empty()) return matches(pattern.first, x) || matches(pattern.first, y);
  return (matches(pattern.first, x) && matches(pattern.second, y)) ||
         (matches(pattern.first, y) && matches(pattern.second, x));
}

bool is_pattern(const std::string& pattern) {
  return pattern.find_first_of("*?") != std::string::npos;
}

}  // namespace ovoid::anim
