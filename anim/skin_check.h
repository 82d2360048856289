// ovoid::anim::SkinChecker — the skin's answer for one character at one frame: which regions'
// deformed triangles intersect, found through certified ellipsoid culling, refitted trees and
// exact triangle tests.
//
// Once per character (prepare_skin_checker):
//   - the regions' ellipsoids in their joints' frames (skin_bound.h, region_ellipsoids);
//   - a tree per region (skin_tree.h) on the rest pose;
//   - the pairs never checked, each with its reason: "parent-child" (one region's joint is the
//     nearest ancestor joint with a region of the other's), "mesh-adjacent" (the regions share a
//     vertex: a joint's faces), "fingers of one hand" (both joints in one hand's subtree: see
//     hand_roots; fingers and palm segments touch each other in every grip, as the issue and
//     ../shared/DESIGN.md leave them out), "intersecting in the rest pose" (their triangles
//     intersect in the skeleton's rest pose, decided on the skin by intersect_regions — a rest-pose
//     ellipsoid overlap is no reason). Every other pair of regions is checked at every frame.
// Per frame (check_skin_frame):
//   1. deform the skin (linear blend skinning, skin.h);
//   2. place each region's ellipsoid with its joint's world transform and grow it until it holds
//      the region's deformed vertices, certified (skin_bound.h);
//   3. for each checked pair: classify (core/classify.h, certified) the two ellipsoids; Separated
//      proves the regions' triangles disjoint (each triangle lies in the convex hull of its
//      vertices, inside its ellipsoid); otherwise refit the two trees (once per frame each) and
//      intersect_regions decides, exactly.
// The answer therefore equals that of testing every triangle pair of every checked region pair.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "anim/rig.h"
#include "anim/skin.h"
#include "anim/skin_bound.h"
#include "anim/skin_tree.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

struct SkinSkippedPair {
  int a = -1, b = -1;  ///< region indices, a < b
  std::string reason;  ///< "parent-child", "mesh-adjacent", "fingers of one hand",
                       ///< "intersecting in the rest pose"
};

/// Per joint: the joint that the unbroken chain of hand parts (body_part Hand, Finger or Thumb,
/// rig.h) holding it hangs on (the forearm; the chain's top itself for a root), or -1 when the
/// joint is not a hand part. Two joints with the same non-negative value are parts of one hand.
std::vector<int> hand_roots(const Skeleton& skeleton);

struct SkinChecker {
  Skin skin;
  std::vector<RigEllipsoid> bounds;        ///< per region, in its joint's frame
  std::vector<RegionTree> trees;           ///< per region
  std::vector<std::pair<int, int>> pairs;  ///< region pairs checked at every frame (a < b)
  std::vector<SkinSkippedPair> skipped;    ///< the others, with their reasons
  // Per-frame scratch (check_skin_frame allocates nothing once these have grown).
  std::vector<Eigen::Vector3d> positions;  ///< the last frame's deformed skin, world
  std::vector<Ellipsoid> world;            ///< the last frame's certified region ellipsoids
  std::vector<int> refitted_at;            ///< per region: the frame serial of its last refit
  int serial = 0;
};

/// Prepares the checker of a character's skin (the rig gives the regions' bone ellipsoids).
/// animated = false (a file checked as it stands, its one frame the rest pose): only
/// mesh-adjacent pairs are skipped, as check_scene skips only same-bone pairs there.
/// Precondition: skin = import_skin(character.path, character) or built for its skeleton.
SkinChecker prepare_skin_checker(const Character& character, const Rig& rig, Skin skin,
                                 bool animated = true);

struct SkinHit {
  int a = -1, b = -1;  ///< region indices, a < b (Skin::regions[a].joint names the bone)
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();  ///< world, file units
  double depth = 0.0;                                 ///< file units (skin_tree.h)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();   ///< unit, a towards b (skin_tree.h)
};

struct SkinFrameStats {
  int pairs = 0;            ///< checked pairs
  int culled = 0;           ///< of them, separated ellipsoids
  int confirmed = 0;        ///< of them, tested on the triangles
  int grown = 0;            ///< regions whose placed ellipsoid had to grow
  long triangle_tests = 0;  ///< exact triangle–triangle tests
};

struct SkinFrameResult {
  std::vector<SkinHit> hits;  ///< intersecting pairs, ascending (a, b)
  SkinFrameStats stats;
};

/// The skin's answer at a frame whose joints' world transforms are `joint_world` (one per joint,
/// forward_kinematics with the character's placement). Leaves the deformed skin and the
/// certified ellipsoids in checker.positions and checker.world. with_depth = false skips the
/// contact depth (the hits are the same).
SkinFrameResult check_skin_frame(SkinChecker& checker,
                                 const std::vector<Eigen::Affine3d>& joint_world,
                                 bool with_depth = true);

}  // namespace ovoid::anim
