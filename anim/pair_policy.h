// ovoid::anim::pair_policy — which ellipsoid pairs of one character a human body can never get
// wrong, and why; and the scene's name patterns (`ignore`, `check`).
//
// The rules, decided once from the skeleton and the rig (no pose, no frame loop), in this order:
//   same bone       both ellipsoids ride one joint (the body model's two forearm halves);
//   parent-child    one's joint is the nearest ellipsoid-carrying ancestor of the other's (the
//                   carrier tree: a joint's parent there is its nearest ancestor that carries an
//                   ellipsoid, as check_scene has always done);
//   siblings at one joint
//                   both are digits (Finger or Thumb) of one hand (the topmost joint of the run
//                   of hand joints above them is the same: fingers and thumb of one hand), or
//                   they have the same carrier parent and their joints start within
//                   kSiblingJointFraction of the character's size of each other (CMU's
//                   LHipJoint/RHipJoint, two collars at one chest joint);
//   joint neighbourhood
//                   at most 2 links apart in the carrier tree (through one joint between them)
//                   AND their body parts form a pair of in_joint_neighbourhood's table: tissue
//                   that any real body overlaps around that joint (pelvis–thigh at the hip,
//                   chest–upper arm at the shoulder, neck–clavicle, ...).
// Everything else is checked: hand vs torso, forearm vs thigh, thigh vs thigh, hand vs hand,
// head vs hand. The part of an ellipsoid is RigEllipsoid::part where the rig sets it (the body
// model's torso pieces), else body_part() of its joint's name (rig.h).
//
// Pairs that overlap in the rest pose are the pair_filter stage's (they need the posed rig);
// pairs of two characters are never skipped here.
#pragma once

#include <string>
#include <vector>

#include "anim/import.h"
#include "anim/rig.h"

namespace ovoid::anim {

enum class PairRule { Checked, SameBone, ParentChild, Siblings, JointNeighbourhood };

/// The reason as reports write it: "same bone", "parent-child", "siblings at one joint",
/// "joint neighbourhood"; "" for Checked.
const char* to_string(PairRule rule);

/// Two joints whose rest-pose origins are closer than this fraction of character_size() are "at
/// one joint" (2 %: 3.5 cm on a 1.75 m body, less than a joint's own radius).
inline constexpr double kSiblingJointFraction = 0.02;

/// The neighbourhood table: true when parts p and q (in either order) overlap in any real body
/// wherever their segments meet at a joint. Documented in pair_policy.cpp and docs/anim.md.
bool in_joint_neighbourhood(BodyPart p, BodyPart q);

/// The body part an ellipsoid of `rig` models (see above).
BodyPart ellipsoid_part(const Skeleton& skeleton, const RigEllipsoid& e);

/// The rule of every pair of one character's rig.
struct PairPolicy {
  int size = 0;                 ///< rig.ellipsoids.size()
  std::vector<PairRule> rules;  ///< size × size, symmetric; the diagonal is SameBone
  PairRule rule(int a, int b) const { return rules[static_cast<size_t>(a) * size + b]; }
};
/// The carrier tree: each joint's nearest proper ancestor that carries an ellipsoid of `rig`
/// (-1: none). Parent-child pairs are the pairs (j, up[j]).
std::vector<int> carrier_parents(const Skeleton& skeleton, const Rig& rig);

PairPolicy pair_policy(const Character& character, const Rig& rig);

/// Glob match of a whole name: '*' any run of characters (also none, also '/'), '?' one
/// character, everything else itself (case-sensitive, bytes). matches("*Hand*", "LeftHand").
bool matches(const std::string& pattern, const std::string& name);

/// A scene `ignore` / `check` entry: a pair of patterns, or one pattern (second empty) that
/// selects every pair with an ellipsoid it matches.
struct PairPattern {
  std::string first, second;
};
/// True when the pair {x, y} (either order) is selected by `pattern`.
bool pair_matches(const PairPattern& pattern, const std::string& x, const std::string& y);
/// True when `pattern` contains '*' or '?'.
bool is_pattern(const std::string& pattern);

}  // namespace ovoid::anim
