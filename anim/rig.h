// ovoid::anim::Rig — the ellipsoids a character carries, each fixed in one joint's frame.
//
// build_segment_rig makes the rig of a character without a usable mesh (mocap): one ellipsoid per
// bone segment, from the joint to its child (or its End Site). In the joint's frame the ellipsoid
// is centred on the segment's midpoint; its first semi-axis lies along the segment and is half the
// segment's length plus a margin (kSegmentMarginFraction of its thickest cross semi-axis, so that
// the joint itself is covered); its two cross semi-axes come from a proportion table keyed by the
// joint's name (CMU, Mixamo, 3ds Max Biped in English and German, Second-Life/DAZ, glTF sample
// names), as fractions of the character's size H (the largest extent of its rest-pose joints).
// Torso parts and the head are body-shaped: their wider cross axis points along the character's
// left–right direction (from its right-side joints to its left-side ones in the rest pose).
// A joint with several children aims at their mean when that is long enough; when the ends
// spread around the joint (a pelvis between the hips and the spine) the ellipsoid is centred on
// the centroid of the joint and its ends instead, its axis towards the farthest of them.
// A leaf bone of a skin (no child, no end site) continues its parent bone's direction by half the
// incoming segment; other joints without a segment (zero offsets) get no ellipsoid.
// Every value can be overridden by a scene file (scene.h).
//
// world_ellipsoid places a rig ellipsoid with its joint's world transform. Joint transforms may
// scale: a uniform scale multiplies the radii; any other linear part is handled exactly through
// the ellipsoid's image {W x : x in E}, whose axes and radii come from an SVD.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "anim/import.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// The body parts of the proportion table.
enum class BodyPart {
  Head,
  Neck,
  Chest,
  Spine,
  Pelvis,
  PelvisSide,
  Clavicle,
  UpperArm,
  ForeArm,
  Hand,
  Finger,
  Thumb,
  Thigh,
  Shin,
  Foot,
  Toe,
  Eye,
  Other
};
/// One ellipsoid in the frame of `joint` (file units, before the joint's world transform).
struct RigEllipsoid {
  std::string name;  ///< the bone name, or BONE#k for a bone's k-th extra ellipsoid
  int joint = -1;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();
  /// What it models when the rig says so (the body model's thorax, abdomen and pelvis sit on
  /// spine bones); Other: what the joint's name says (body_part), as for every other rig.
  BodyPart part = BodyPart::Other;
};

struct Rig {
  std::vector<RigEllipsoid> ellipsoids;
  std::vector<std::string> warnings;  ///< bones left without an ellipsoid, and why
  bool body_model = false;            ///< made by build_body_model (anim/body_model.h)
};

/// Measurements that override the body model's defaults (scene key characters[i].body,
/// docs/anim.md). Radii stay in the file's units.
struct BodyMeasurements {
  double height = 0.0;       ///< stature in file units; 0: estimated from the skeleton
  double girth_scale = 1.0;  ///< multiplies every cross-section radius
  /// Per body part (to_string names: "thigh", "upper-arm", "chest", ...): multiplies its radii.
  std::vector<std::pair<std::string, double>> part_girth_scale;
  /// Per bone name: multiplies the cross-section radii of that bone's ellipsoids.
  std::vector<std::pair<std::string, double>> bone_girth_scale;
};

const char* to_string(BodyPart part);

/// The body part a joint's name denotes (its child's name disambiguates "Shoulder": the clavicle
/// when the child is an arm joint, the upper arm otherwise).
BodyPart body_part(const std::string& joint_name, const std::string& child_name);

/// Cross semi-axes (wide, deep) of a body part as fractions of the character's size H.
Eigen::Vector2d cross_radii_fraction(BodyPart part);

/// +1 for a left-side joint name, -1 for a right-side one, 0 when the name says neither.
int side_of(const std::string& joint_name);

/// The along-the-bone margin as a fraction of the ellipsoid's thickest cross semi-axis.
inline constexpr double kSegmentMarginFraction = 0.5;

/// Segments shorter than this fraction of the character's size H are not bones (zero offsets
/// such as CMU's LHipJoint → Hips).
inline constexpr double kMinSegmentFraction = 1e-3;

/// The character's size H: the largest extent of its rest-pose joint positions (file units).
double character_size(const Character& character);

/// The segment rig of a character (one ellipsoid per bone with a segment).
Rig build_segment_rig(const Character& character);

/// Fitted rig: vertices per bone below this dominant weight are left out (dimensionless, (0, 1]).
/// 0.5 keeps the vertices a bone moves more than all others together.
inline constexpr double kDefaultSkinWeightThreshold = 0.5;

/// Bones with fewer body vertices than this get no fitted ellipsoid (a fit needs 4 points that
/// span space; 10 keeps stray vertices of a neighbour's skin from making a needle).
inline constexpr int kMinFitVertices = 10;

/// The fitted rig: one ellipsoid per bone holding its body vertices (Character::skin with weight
/// >= weight_threshold), fitted in the bone's frame by the minimum-volume enclosing ellipsoid
/// (ovoid::fit, core/fit.h), so it holds every such vertex. Bones with fewer than
/// kMinFitVertices vertices, or whose vertices are flat, get none (listed in Rig::warnings).
Rig build_fitted_rig(const Character& character,
                     double weight_threshold = kDefaultSkinWeightThreshold);

/// Which rig build_rig makes.
enum class RigKind {
  /// fitted when the file has body vertices (a skin or rigid meshes); else the body model when
  /// the skeleton is human (is_human_skeleton, body_model.h); else segments
  Auto,
  Segments,  ///< build_segment_rig
  Fitted,    ///< build_fitted_rig
  Body,      ///< build_body_model (the segment rig and a warning when the skeleton is not human)
};

/// The rig of `kind` (Fitted on a character without body vertices throws InputError);
/// `body` is used by the body model only.
Rig build_rig(const Character& character, RigKind kind,
              double weight_threshold = kDefaultSkinWeightThreshold,
              const BodyMeasurements& body = {});

/// The world ellipsoid of `e` for its joint's world transform.
Ellipsoid world_ellipsoid(const Eigen::Affine3d& joint_world, const RigEllipsoid& e);

/// The same for a similarity joint transform (no matrix work: centre t + s R c, orientation
/// q_joint · q_e, radii s r).
Ellipsoid world_ellipsoid(const Similarity& joint_world, const RigEllipsoid& e);

}  // namespace ovoid::anim
