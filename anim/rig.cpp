#include "anim/rig.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

#include "anim/body_model.h"
#include "core/error.h"
#include "core/fit.h"
#include "core/text.h"

namespace ovoid::anim {
namespace {

bool has(const std::string& s, const char* word) {
  return s.find(word) != std::string::npos;
}

bool has_any(const std::string& s, std::initializer_list<const char*> words) {
  for (const char* w : words) {
    if (has(s, w)) return true;
  }
  return false;
}

/// Part keywords that may follow a one-letter side prefix (CMU "lhand", DAZ "rShldr").
const std::initializer_list<const char*> kSidePrefixed = {
    "hand",  "finger", "thumb", "hip",     "collar", "shldr",    "forearm",
    "thigh", "shin",   "foot",  "buttock", "eye",    "shoulder", "elbow",
    "wrist", "knee",   "ankle", "toe",     "upleg",  "arm",      "leg"};

/// A child joint that is neither bone nor end site still ends a segment when it is a plain joint
/// of the hierarchy: not a helper (Biped footsteps), with children of its own or a "Nub" below.
bool is_segment_joint(const Character& character, int joint) {
  const std::string l = lower(character.skeleton.joints[joint].name);
  if (l.empty() || has_any(l, {"footsteps", "schritte", "$"})) return false;
  for (const Joint& j : character.skeleton.joints) {
    if (j.parent == joint) return true;
  }
  return false;
}

}  // namespace

const char* to_string(BodyPart part) {
  switch (part) {
    case BodyPart::Head:
      return "head";
    case BodyPart::Neck:
      return "neck";
    case BodyPart::Chest:
      return "chest";
    case BodyPart::Spine:
      return "spine";
    case BodyPart::Pelvis:
      return "pelvis";
    case BodyPart::PelvisSide:
      return "pelvis-side";
    case BodyPart::Clavicle:
      return "clavicle";
    case BodyPart::UpperArm:
      return "upper-arm";
    case BodyPart::ForeArm:
      return "forearm";
    case BodyPart::Hand:
      return "hand";
    case BodyPart::Finger:
      return "finger";
    case BodyPart::Thumb:
      return "thumb";
    case BodyPart::Thigh:
      return "thigh";
    case BodyPart::Shin:
      return "shin";
    case BodyPart::Foot:
      return "foot";
    case BodyPart::Toe:
      return "toe";
    case BodyPart::Eye:
      return "eye";
    case BodyPart::Other:
      return "other";
  }
  return "other";
}

int side_of(const std::string& name) {
  const std::string l = lower(name);
  if (has_any(l, {"left", "_l_", " l ", "links"}) ||
      (l.size() > 2 && l.compare(l.size() - 2, 2, "_l") == 0))
    return 1;
  if (has_any(l, {"right", "_r_", " r ", "rechts"}) ||
      (l.size() > 2 && l.compare(l.size() - 2, 2, "_r") == 0))
    return -1;
  if (l.size() > 1 && (l[0] == 'l' || l[0] == 'r')) {
    const std::string rest = l.substr(1);
    for (const char* w : kSidePrefixed) {
      if (rest.rfind(w, 0) == 0) return l[0] == 'l' ? 1 : -1;
    }
  }
  return 0;
}

BodyPart body_part(const std::string& joint_name, const std::string& child_name) {
  const std::string n = lower(joint_name);
  const std::string child = lower(child_name);
  if (has(n, "eye")) return BodyPart::Eye;
  if (has(n, "thumb")) return BodyPart::Thumb;
  if (has_any(n, {"finger", "index", "mid", "ring", "pinky"})) return BodyPart::Finger;
  if (has_any(n, {"forearm", "lowerarm", "unterarm", "elbow"})) return BodyPart::ForeArm;
  if (has_any(n, {"hand", "wrist", "palm"})) return BodyPart::Hand;
  if (has_any(n, {"collar", "clavicle", "schl"})) return BodyPart::Clavicle;
  if (has(n, "shoulder")) {
    return has(child, "arm") && !has(child, "fore") ? BodyPart::Clavicle : BodyPart::UpperArm;
  }
  if (has_any(n, {"upperarm", "uparm", "oberarm", "shldr", "arm"})) return BodyPart::UpperArm;
  if (has_any(n, {"toe", "zeh"})) return BodyPart::Toe;
  if (has_any(n, {"foot", "ankle", "fu_", "fuss"})) return BodyPart::Foot;
  if (has_any(n, {"upleg", "thigh", "oberschenkel", "upperleg"})) return BodyPart::Thigh;
  if (has_any(n, {"shin", "knee", "calf", "unterschenkel", "lowerleg", "leg"}))
    return BodyPart::Shin;
  if (has_any(n, {"hipjoint", "buttock"})) return BodyPart::PelvisSide;
  if (has(n, "hip")) return side_of(joint_name) != 0 ? BodyPart::Thigh : BodyPart::Pelvis;
  if (has_any(n, {"pelvis", "becken", "root"})) return BodyPart::Pelvis;
  if (has_any(n, {"head", "kopf"})) return BodyPart::Head;
  if (has_any(n, {"neck", "hals"})) return BodyPart::Neck;
  if (has_any(n, {"chest", "torso", "thorax"})) return BodyPart::Chest;
  if (has_any(n, {"spine", "abdomen", "back", "wirbels", "waist", "belly"}) || n == "ab") {
    return BodyPart::Spine;
  }
  return BodyPart::Other;
}

Eigen::Vector2d cross_radii_fraction(BodyPart part) {
  switch (part) {
    case BodyPart::Head:
      return {0.055, 0.06};
    case BodyPart::Neck:
      return {0.028, 0.028};
    case BodyPart::Chest:
      return {0.10, 0.065};
    case BodyPart::Spine:
      return {0.09, 0.06};
    case BodyPart::Pelvis:
      return {0.095, 0.065};
    case BodyPart::PelvisSide:
      return {0.035, 0.035};
    case BodyPart::Clavicle:
      return {0.022, 0.022};
    case BodyPart::UpperArm:
      return {0.03, 0.03};
    case BodyPart::ForeArm:
      return {0.025, 0.025};
    case BodyPart::Hand:
      return {0.022, 0.014};
    case BodyPart::Finger:
      return {0.006, 0.006};
    case BodyPart::Thumb:
      return {0.008, 0.008};
    case BodyPart::Thigh:
      return {0.048, 0.048};
    case BodyPart::Shin:
      return {0.036, 0.036};
    case BodyPart::Foot:
      return {0.026, 0.02};
    case BodyPart::Toe:
      return {0.02, 0.014};
    case BodyPart::Eye:
      return {0.008, 0.008};
    case BodyPart::Other:
      return {0.02, 0.02};
  }
  return {0.02, 0.02};
}

double character_size(const Character& character) {
  const std::vector<Eigen::Affine3d> world =
      forward_kinematics(character.skeleton, rest_pose(character.skeleton));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int j = 0; j < character.skeleton.size(); ++j) {
    if (!character.is_bone[j] && !character.is_end_site[j]) continue;
    lo = lo.cwiseMin(world[j].translation());
    hi = hi.cwiseMax(world[j].translation());
  }
  if (!(lo.array() <= hi.array()).all()) return 1.0;
  const double size = (hi - lo).maxCoeff();
  return size > 0 ? size : 1.0;
}

namespace {

/// Left-right direction of the character in the rest pose (world frame): from the mean of its
/// right-side bones to that of its left, or +x when the sides are missing or coincide.
Eigen::Vector3d lateral_direction(const Character& character,
                                  const std::vector<Eigen::Affine3d>& world, double size) {
  const Skeleton& skeleton = character.skeleton;
  Eigen::Vector3d left = Eigen::Vector3d::Zero(), right = Eigen::Vector3d::Zero();
  int n_left = 0, n_right = 0;
  for (int j = 0; j < skeleton.size(); ++j) {
    if (!character.is_bone[j]) continue;
    const int side = side_of(skeleton.joints[j].name);
    if (side > 0) left += world[j].translation(), ++n_left;
    if (side < 0) right += world[j].translation(), ++n_right;
  }
  Eigen::Vector3d lateral = Eigen::Vector3d::UnitX();
  if (n_left > 0 && n_right > 0) {
    const Eigen::Vector3d d = left / n_left - right / n_right;
    if (d.norm() > kMinSegmentFraction * size) lateral = d.normalized();
  }
  return lateral;
}

/// The ends of joint j's segment, in the joint's frame, and the name of its longest child.
struct SegmentEnds {
  std::vector<Eigen::Vector3d> ends;
  std::string child_name;
};

/// Segment ends in the joint's frame: its child joints at a non-zero distance, looking through
/// children that sit on the joint itself (CMU's Chest2 → lowerneck / collars, LeftWrist →
/// lhand are zero offsets: the segment goes on to their own children).
SegmentEnds segment_ends(const Character& character, const std::vector<Eigen::Affine3d>& world,
                         const std::vector<std::vector<int>>& children, double size, int j) {
  SegmentEnds out;
  double longest = 0.0;
  const Eigen::Affine3d to_joint = world[j].inverse();
  std::vector<int> pending(children[j].begin(), children[j].end());
  while (!pending.empty()) {
    const int c = pending.back();
    pending.pop_back();
    // Any child joint ends a segment: bones, end sites, and un-animated joints of a node
    // hierarchy (3ds Max Biped fingers and neck); helpers and mesh-only nodes do not.
    if (!character.is_bone[c] && !character.is_end_site[c] && !is_segment_joint(character, c)) {
      continue;
    }
    const double world_length = (world[c].translation() - world[j].translation()).norm();
    if (world_length <= kMinSegmentFraction * size) {
      pending.insert(pending.end(), children[c].begin(), children[c].end());
      continue;
    }
    out.ends.push_back(to_joint * world[c].translation());
    if (world_length > longest) {
      longest = world_length, out.child_name = character.skeleton.joints[c].name;
    }
  }
  return out;
}

/// The segment: centre, unit axis and half length, in the joint's frame.
struct Segment {
  Eigen::Vector3d center, axis;
  double half_length;
};

/// A leaf bone of a skin: continue its parent's direction by half the incoming segment. None for
/// a character without a skin, a root, a bone under a non-bone, or a zero incoming offset.
std::optional<Segment> leaf_segment(const Character& character, int j) {
  const Skeleton& skeleton = character.skeleton;
  const LocalTransform& rest = skeleton.joints[j].rest;
  const int parent = skeleton.joints[j].parent;
  if (character.skin.empty() || parent < 0 || !character.is_bone[parent] ||
      rest.translation.norm() <= 0) {
    return std::nullopt;
  }
  const Eigen::Vector3d end =
      0.5 * (rest.rotation.conjugate() * rest.translation).cwiseQuotient(rest.scale);
  return Segment{0.5 * end, end.normalized(), 0.5 * end.norm()};
}

/// The segment from the joint to its (non-empty) ends.
Segment segment_to_ends(const std::vector<Eigen::Vector3d>& ends) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), far = ends.front();
  for (const Eigen::Vector3d& e : ends) {
    mean += e;
    if (e.norm() > far.norm()) far = e;
  }
  mean /= static_cast<double>(ends.size());
  if (ends.size() == 1 || mean.norm() >= 0.5 * far.norm()) {
    return Segment{0.5 * mean, mean.normalized(), 0.5 * mean.norm()};
  }
  // Ends spread around the joint (a pelvis between hips and spine): centre on the centroid
  // of the joint and its ends, the axis towards the end farthest from it, long enough to
  // reach every end's projection.
  Segment s;
  s.center = mean * (static_cast<double>(ends.size()) / (ends.size() + 1));
  Eigen::Vector3d farthest = ends.front() - s.center;
  for (const Eigen::Vector3d& e : ends) {
    if ((e - s.center).norm() > farthest.norm()) farthest = e - s.center;
  }
  s.axis = farthest.normalized();
  s.half_length = std::abs(s.center.dot(s.axis));
  for (const Eigen::Vector3d& e : ends)
    s.half_length = std::max(s.half_length, std::abs((e - s.center).dot(s.axis)));
  return s;
}

/// The ellipsoid around joint j's segment: long axis along the segment, the wide cross axis along
/// the character's lateral direction, cross radii from the body part. None when the joint frame
/// is degenerate.
std::optional<RigEllipsoid> segment_ellipsoid(const Character& character,
                                              const Eigen::Affine3d& joint_world, int j,
                                              const Segment& segment, const std::string& child_name,
                                              const Eigen::Vector3d& lateral, double size) {
  const std::string& name = character.skeleton.joints[j].name;
  const BodyPart part = body_part(name, child_name);
  // The joint frame may scale: convert world-sized radii into joint units.
  const Eigen::Matrix3d linear = joint_world.linear();
  const double joint_scale = std::cbrt(std::abs(linear.determinant()));
  if (!(joint_scale > 0)) return std::nullopt;
  const Eigen::Vector2d cross = cross_radii_fraction(part) * size / joint_scale;
  const Eigen::Vector3d& axis = segment.axis;
  // The wide cross axis along the lateral direction, in the joint's frame.
  Eigen::Vector3d wide = linear.inverse() * lateral;
  wide -= wide.dot(axis) * axis;
  if (wide.norm() < 1e-6) {
    wide = axis.unitOrthogonal();
  }
  wide.normalize();
  const Eigen::Vector3d deep = axis.cross(wide);
  Eigen::Matrix3d frame;
  frame << axis, wide, deep;
  RigEllipsoid e;
  e.name = name;
  e.joint = j;
  e.center = segment.center;
  e.rotation = Eigen::Quaterniond(frame).normalized();
  e.radii = Eigen::Vector3d(segment.half_length + kSegmentMarginFraction * cross.maxCoeff(),
                            cross(0), cross(1));
  return e;
}

}  // namespace

Rig build_segment_rig(const Character& character) {
  const Skeleton& skeleton = character.skeleton;
  const std::vector<Eigen::Affine3d> world = forward_kinematics(skeleton, rest_pose(skeleton));
  const std::vector<std::vector<int>> children = skeleton.children();
  const double size = character_size(character);
  const Eigen::Vector3d lateral = lateral_direction(character, world, size);

  Rig rig;
  for (int j = 0; j < skeleton.size(); ++j) {
    if (!character.is_bone[j]) continue;
    const SegmentEnds ends = segment_ends(character, world, children, size, j);
    const std::optional<Segment> segment =
        ends.ends.empty() ? leaf_segment(character, j) : segment_to_ends(ends.ends);
    if (!segment) continue;
    const std::optional<RigEllipsoid> e =
        segment_ellipsoid(character, world[j], j, *segment, ends.child_name, lateral, size);
    if (e) rig.ellipsoids.push_back(*e);
  }
  return rig;
}

Rig build_fitted_rig(const Character& character, double weight_threshold) {
  const Skeleton& skeleton = character.skeleton;
  std::vector<std::vector<Eigen::Vector3d>> points(skeleton.joints.size());
  for (const SkinVertex& v : character.skin) {
    if (v.weight >= weight_threshold) points[v.joint].push_back(v.position);
  }
  Rig rig;
  for (int j = 0; j < skeleton.size(); ++j) {
    if (!character.is_bone[j]) continue;
    const std::string& name = skeleton.joints[j].name;
    if (static_cast<int>(points[j].size()) < kMinFitVertices) {
      if (!points[j].empty()) {
        rig.warnings.push_back(
            character.path + ": bone '" + name + "' has " + std::to_string(points[j].size()) +
            " vertices with weight >= " + std::to_string(weight_threshold) + " (fewer than " +
            std::to_string(kMinFitVertices) + "): no ellipsoid");
      }
      continue;
    }
    try {
      const FitResult fitted = fit(FitMethod::Mvee, points[j], {});
      RigEllipsoid e;
      e.name = name;
      e.joint = j;
      e.center = fitted.ellipsoid.center();
      e.rotation = fitted.ellipsoid.orientation().normalized();
      e.radii = fitted.ellipsoid.radii();
      rig.ellipsoids.push_back(e);
      if (!fitted.converged) {
        rig.warnings.push_back(character.path + ": bone '" + name +
                               "': the minimum-volume fit did not converge "
                               "(the ellipsoid still holds every vertex)");
      }
    } catch (const InputError& error) {
      rig.warnings.push_back(character.path + ": bone '" + name + "': no ellipsoid (" +
                             error.what() + ")");
    }
  }
  return rig;
}

Rig build_rig(const Character& character, RigKind kind, double weight_threshold,
              const BodyMeasurements& body) {
  if (kind == RigKind::Segments) return build_segment_rig(character);
  if (kind == RigKind::Body || (kind == RigKind::Auto && character.skin.empty())) {
    // A skeleton that is not human gets the segment rig and a warning that says so.
    return build_body_model(character, body).rig;
  }
  if (character.skin.empty()) {
    throw InputError(character.path +
                     ": no skin or meshes to fit ellipsoids to (use the segment rig)");
  }
  return build_fitted_rig(character, weight_threshold);
}

Ellipsoid world_ellipsoid(const Eigen::Affine3d& joint_world, const RigEllipsoid& e) {
  const Eigen::Vector3d center = joint_world * e.center;
  const Eigen::Matrix3d linear = joint_world.linear() * e.rotation.toRotationMatrix();
  // An overflowing pose (a placement scale of 1e308) is reported here: Eigen's SVD of a matrix
  // with infinities leaves its U uninitialised (valgrind).
  if (!center.allFinite() || !linear.allFinite()) {
    throw InputError("ellipsoid: the world pose is not finite (centre " +
                     std::to_string(center.x()) + " " + std::to_string(center.y()) + " " +
                     std::to_string(center.z()) + ")");
  }
  // Fast path: the joint's linear part is a rotation times a uniform scale k (then the columns of
  // `linear` are orthogonal with equal norms k).
  const Eigen::Matrix3d gram = linear.transpose() * linear;
  const double k2 = gram.trace() / 3.0;
  const double off = std::abs(gram(0, 1)) + std::abs(gram(0, 2)) + std::abs(gram(1, 2));
  const double spread =
      std::abs(gram(0, 0) - k2) + std::abs(gram(1, 1) - k2) + std::abs(gram(2, 2) - k2);
  if (off + spread <= 1e-12 * k2) {
    const double k = std::sqrt(k2);
    Eigen::Matrix3d rotation = linear / k;
    if (rotation.determinant() < 0) rotation.col(2) = -rotation.col(2);
    return Ellipsoid(center, Eigen::Quaterniond(rotation), e.radii * k);
  }
  // General linear part: {L D u : |u| <= 1} has axes U and radii Σ of the SVD L D = U Σ V^T.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(linear * e.radii.asDiagonal(), Eigen::ComputeFullU);
  Eigen::Matrix3d u = svd.matrixU();
  if (u.determinant() < 0) u.col(2) = -u.col(2);
  return Ellipsoid(center, Eigen::Quaterniond(u), svd.singularValues());
}

Ellipsoid world_ellipsoid(const Similarity& joint_world, const RigEllipsoid& e) {
  return Ellipsoid(joint_world.translation + joint_world.scale * (joint_world.rotation * e.center),
                   joint_world.rotation * e.rotation, joint_world.scale * e.radii);
}

}  // namespace ovoid::anim
