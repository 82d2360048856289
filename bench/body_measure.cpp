// Issue 13's measurement: on real mocap, how many frames of a clip still have a collision deeper
// than the contact tolerance, for the generic segment rig with every pair checked except those
// check_scene skipped before this issue (same bone, parent–child, rest-pose overlap: "before"),
// and for the body model with the pair policy (anim/pair_policy.h) plus the rest-pose overlaps
// ("after").
//
// Posing as check_scene does (anim/step.cpp): sample_into, forward_kinematics_similarity,
// world_ellipsoid; each non-skipped pair of one character is classified (ovoid::classify,
// certified) and, where it collides, contact() gives the depth (core/contact.h:
// (1 - s)(σ_A(n) + σ_B(n)), exact for spheres). A frame has a collision when some pair is
// deeper than the tolerance: 1 cm on a 1.75 m body, scaled by the body model's stature estimate
// (issue 13; the same tolerance for both rigs). "before, any touch" counts every colliding pair
// (overlapping or touching, depth -1 as the bound: today's `ovoid check` default).
//
// Usage: ovoid_body_measure [--tolerance-fraction F] [--girth-scale K] [--part NAME=K]... [--pairs]
// [--geometry] [--joints K,K,...] CLIP.bvh...
//   prints one Markdown row per clip: clip, frames, stature (file units), frames with a collision
//   before / after (and %); --pairs lists the colliding pairs after, with their frame counts.
//   --geometry: instead, a body-model-free audit of the clip's own skeleton: per frame, how close
//   either forearm's axis (elbow to wrist joint) comes to the trunk's axis (the polyline from the
//   hip joints' midpoint up the spine joints to the shoulder joints' midpoint, posed), in units
//   of the stature H. No adult trunk
//   leaves a forearm axis room within its own half-depth plus the forearm's radius: ANSUR II's
//   5th-percentile waist depth / 2 is .054 H (men, 18.8 of 175.6 cm; BODY.md §2), the wrist radius
//   .015 H. Prints the shoulder joints' half-distance in the rest pose, the smallest approach, its
//   frame, and the frames closer than .03/.05/.07 H.
//   --joints K,K,...: instead, the world position of every joint (End Sites left out) at those
//   frames, one "frame name x y z" line each (file units), as check_scene poses them — to compare
//   with an independent reader (docs/tools/blender_bvh_joints.py, docs/tools/compare_joints.py).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "anim/body_model.h"
#include "anim/clip.h"
#include "anim/import.h"
#include "anim/pair_policy.h"
#include "anim/rig.h"
#include "core/broadphase.h"
#include "core/classify.h"
#include "core/contact.h"

namespace {

using namespace ovoid;
using namespace ovoid::anim;

/// What a pair of parts is, for the breakdown: arm–trunk, arm–arm, arm–head, arm–leg, leg–leg,
/// leg–trunk, other.
std::string pair_class(BodyPart p, BodyPart q) {
  auto group = [](BodyPart x) {
    switch (x) {
      case BodyPart::UpperArm:
      case BodyPart::ForeArm:
      case BodyPart::Hand:
      case BodyPart::Finger:
      case BodyPart::Thumb:
        return 0;  // arm
      case BodyPart::Thigh:
      case BodyPart::Shin:
      case BodyPart::Foot:
      case BodyPart::Toe:
        return 1;  // leg
      case BodyPart::Head:
      case BodyPart::Neck:
      case BodyPart::Eye:
        return 2;  // head
      default:
        return 3;  // trunk
    }
  };
  static const char* names[] = {"arm", "leg", "head", "trunk"};
  int a = group(p), b = group(q);
  if (a > b) std::swap(a, b);
  return std::string(names[a]) + "–" + names[b];
}

struct Count {
  int frames = 0;
  int flagged = 0;
  struct Pair {
    int frames = 0, first = -1, deepest = -1;
    double depth = 0.0;  // the deepest, in tolerances
  };
  std::map<std::string, Pair> pairs;   // "a – b" -> frames deeper than the tolerance
  std::map<std::string, int> classes;  // body-part class -> frames with such a collision
};

std::vector<Ellipsoid> posed(const Character& c, const Rig& rig, const Pose& pose,
                             std::vector<Similarity>& world) {
  forward_kinematics_similarity(c.skeleton, pose, Similarity{}, world);
  std::vector<Ellipsoid> out;
  for (const RigEllipsoid& e : rig.ellipsoids) out.push_back(world_ellipsoid(world[e.joint], e));
  return out;
}

/// skip[i * n + j]: the pair is never checked.
std::vector<char> skipped_pairs(const Character& c, const Rig& rig, bool policy) {
  const int n = static_cast<int>(rig.ellipsoids.size());
  std::vector<char> skip(static_cast<size_t>(n) * n, 0);
  std::vector<Similarity> world;
  const std::vector<Ellipsoid> rest = posed(c, rig, rest_pose(c.skeleton), world);
  const PairPolicy rules = pair_policy(c, rig);
  // The "before" skips: same bone, parent–child in the carrier tree (pair_policy's two first
  // rules are exactly check_scene's), and rest-pose overlaps (both).
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const PairRule r = rules.rule(i, j);
      bool s = r == PairRule::SameBone || r == PairRule::ParentChild;
      if (policy) s = r != PairRule::Checked;
      if (!s) s = collides(classify(rest[i], rest[j]).relation);
      skip[static_cast<size_t>(i) * n + j] = s;
    }
  }
  return skip;
}

Count measure(const Character& c, const Clip& clip, const Rig& rig, const std::vector<char>& skip,
              double tolerance) {
  Count count;
  const int n = static_cast<int>(rig.ellipsoids.size());
  const int frames = clip.frame_count();
  Pose pose;
  std::vector<Similarity> world;
  for (int k = 0; k < frames; ++k) {
    sample_into(c.skeleton, clip, clip.start + k / clip.fps, pose);
    const std::vector<Ellipsoid> e = posed(c, rig, pose, world);
    bool flagged = false;
    std::set<std::string> classes;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (skip[static_cast<size_t>(i) * n + j]) continue;
        if (!boxes_overlap(e[i].aabb(), e[j].aabb())) continue;
        if (!collides(classify(e[i], e[j]).relation)) continue;
        const double depth = contact(e[i], e[j]).depth;
        if (depth <= tolerance) continue;
        flagged = true;
        classes.insert(pair_class(ellipsoid_part(c.skeleton, rig.ellipsoids[i]),
                                  ellipsoid_part(c.skeleton, rig.ellipsoids[j])));
        Count::Pair& p = count.pairs[rig.ellipsoids[i].name + " – " + rig.ellipsoids[j].name];
        if (p.frames++ == 0) p.first = k;
        if (depth / tolerance > p.depth) p.depth = depth / tolerance, p.deepest = k;
      }
    }
    count.flagged += flagged;
    for (const std::string& x : classes) ++count.classes[x];
    ++count.frames;
  }
  return count;
}

/// --geometry (see the header): the nearest approach per frame of a forearm axis to the trunk axis.
void print_geometry(const std::string& path, const Character& c, const Clip& clip, double h) {
  const Skeleton& s = c.skeleton;
  const std::vector<std::vector<int>> children = s.children();
  auto find = [&](BodyPart part, int side) {
    for (int j = 0; j < s.size(); ++j) {
      const std::string child = children[j].empty() ? "" : s.joints[children[j][0]].name;
      if (!c.is_end_site[j] && body_part(s.joints[j].name, child) == part &&
          side_of(s.joints[j].name) == side)
        return j;
    }
    return -1;
  };
  const int lt = find(BodyPart::Thigh, 1), rt = find(BodyPart::Thigh, -1);
  const int lu = find(BodyPart::UpperArm, 1), ru = find(BodyPart::UpperArm, -1);
  const int lf = find(BodyPart::ForeArm, 1), rf = find(BodyPart::ForeArm, -1);
  const int lh = find(BodyPart::Hand, 1), rh = find(BodyPart::Hand, -1);
  const std::string name = std::filesystem::path(path).filename().string();
  if (std::min({lt, rt, lu, ru, lf, rf, lh, rh}) < 0) {
    std::printf("| %s | (no thighs, upper arms, forearms and hands found by name) |\n",
                name.c_str());
    return;
  }
  // The spine joints: the arms' lowest common joint and its ancestors, up from the root (which
  // sits between the hips, as the hip joints' midpoint does), parents first.
  std::vector<int> spine;
  {
    std::vector<int> up_left;
    for (int j = s.joints[lu].parent; j >= 0; j = s.joints[j].parent) up_left.push_back(j);
    int common = -1;
    for (int j = s.joints[ru].parent; j >= 0 && common < 0; j = s.joints[j].parent) {
      if (std::find(up_left.begin(), up_left.end(), j) != up_left.end()) common = j;
    }
    for (int j = common; j >= 0 && s.joints[j].parent >= 0; j = s.joints[j].parent)
      spine.push_back(j);
    std::reverse(spine.begin(), spine.end());
  }
  const std::vector<Eigen::Affine3d> rest = forward_kinematics(s, rest_pose(s));
  const double shoulders = 0.5 * (rest[lu].translation() - rest[ru].translation()).norm() / h;
  const int frames = clip.frame_count();
  double nearest = INFINITY;
  int at = -1, below[3] = {0, 0, 0};
  for (int k = 0; k < frames; ++k) {
    const std::vector<Eigen::Affine3d> w =
        forward_kinematics(s, sample(s, clip, clip.start + k / clip.fps));
    // The trunk's axis: the hip joints' midpoint, the spine joints up to the arms' branching
    // joint, the shoulder joints' midpoint (a polyline: a spine bent sideways or forwards takes
    // the trunk with it). A forearm point counts where it lies beside the axis, not beyond its
    // ends.
    std::vector<Eigen::Vector3d> axis = {0.5 * (w[lt].translation() + w[rt].translation())};
    for (const int j : spine) axis.push_back(w[j].translation());
    axis.push_back(0.5 * (w[lu].translation() + w[ru].translation()));
    double d = INFINITY;
    for (const auto& [elbow, wrist] : {std::pair{lf, lh}, std::pair{rf, rh}}) {
      for (int i = 0; i <= 20; ++i) {  // the forearm axis, every 5 %
        const Eigen::Vector3d x =
            w[elbow].translation() + i / 20.0 * (w[wrist].translation() - w[elbow].translation());
        for (size_t m = 0; m + 1 < axis.size(); ++m) {
          const Eigen::Vector3d p = axis[m], q = axis[m + 1];
          if (!((q - p).squaredNorm() > 0)) continue;
          const double t = (x - p).dot(q - p) / (q - p).squaredNorm();
          const bool first = m == 0, last = m + 2 == axis.size();
          if ((first && t <= 0.0) || (last && t >= 1.0)) continue;
          d = std::min(d, (x - (p + std::clamp(t, 0.0, 1.0) * (q - p))).norm() / h);
        }
      }
    }
    if (d < nearest) nearest = d, at = k;
    for (int b = 0; b < 3; ++b) below[b] += d < 0.03 + 0.02 * b;
  }
  std::printf("| %s | %d | %.3f H | %.4f H (frame %d) | %d | %d | %d |\n", name.c_str(), frames,
              shoulders, nearest, at, below[0], below[1], below[2]);
}

/// --joints (see the header).
void print_joints(const Character& c, const Clip& clip, const std::vector<int>& frames) {
  const Skeleton& s = c.skeleton;
  for (const int k : frames) {
    const std::vector<Eigen::Affine3d> w =
        forward_kinematics(s, sample(s, clip, clip.start + k / clip.fps));
    for (int j = 0; j < s.size(); ++j) {
      if (c.is_end_site[j]) continue;
      const Eigen::Vector3d x = w[j].translation();
      std::printf("%d %s %.9g %.9g %.9g\n", k, s.joints[j].name.c_str(), x.x(), x.y(), x.z());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  double fraction = 0.01 / 1.75;
  bool list_pairs = false, geometry = false;
  std::vector<int> joint_frames;
  ovoid::anim::BodyMeasurements measurements;
  std::vector<std::string> clips;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--tolerance-fraction" && i + 1 < argc) {
      fraction = std::atof(argv[++i]);
    } else if (a == "--girth-scale" && i + 1 < argc) {
      measurements.girth_scale = std::atof(argv[++i]);
    } else if (a == "--part" && i + 1 < argc) {  // NAME=K: one body part's girth scale
      const std::string spec = argv[++i];
      const size_t eq = spec.find('=');
      measurements.part_girth_scale.emplace_back(spec.substr(0, eq),
                                                 std::atof(spec.substr(eq + 1).c_str()));
    } else if (a == "--pairs") {
      list_pairs = true;
    } else if (a == "--geometry") {
      geometry = true;
    } else if (a == "--joints" && i + 1 < argc) {
      std::string list = argv[++i];
      for (size_t at = 0; at < list.size();) {
        const size_t comma = std::min(list.find(',', at), list.size());
        joint_frames.push_back(std::atoi(list.substr(at, comma - at).c_str()));
        at = comma + 1;
      }
    } else {
      clips.push_back(a);
    }
  }
  if (!joint_frames.empty()) {
    for (const std::string& path : clips) {
      const Character c = import_character(path);
      print_joints(c, select_clip(c, ""), joint_frames);
    }
    return 0;
  }
  if (geometry) {
    std::printf(
        "| clip | frames | shoulder joints' half-distance (rest) | nearest forearm axis to the "
        "trunk axis | frames < .03 H | < .05 H | < .07 H |\n|---|---|---|---|---|---|---|\n");
    for (const std::string& path : clips) {
      const Character c = import_character(path);
      print_geometry(path, c, select_clip(c, ""), build_body_model(c, measurements).height);
    }
    return 0;
  }
  std::printf(
      "| clip | frames | stature (file units) | tolerance | before, any touch | before | after "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const std::string& path : clips) {
    const Character c = import_character(path);
    const Clip clip = select_clip(c, "");
    const BodyModel body = build_body_model(c, measurements);
    const double tolerance = fraction * body.height;
    const Rig segments = build_segment_rig(c);
    const std::vector<char> old_skips = skipped_pairs(c, segments, false);
    const Count touch = measure(c, clip, segments, old_skips, -1.0);
    const Count before = measure(c, clip, segments, old_skips, tolerance);
    const Count after = measure(c, clip, body.rig, skipped_pairs(c, body.rig, true), tolerance);
    std::printf("| %s | %d | %.4g | %.3g | %d (%.1f %%) | %d (%.1f %%) | %d (%.1f %%) |\n",
                std::filesystem::path(path).filename().string().c_str(), before.frames, body.height,
                tolerance, touch.flagged, 100.0 * touch.flagged / touch.frames, before.flagged,
                100.0 * before.flagged / before.frames, after.flagged,
                100.0 * after.flagged / after.frames);
    std::printf("    after, frames per class:");
    for (const auto& [name, frames] : after.classes) std::printf(" %s %d;", name.c_str(), frames);
    std::printf("\n");
    if (list_pairs) {
      for (const auto& [pair, p] : after.pairs) {
        std::printf("    after: %s: %d frames (first %d, deepest %d: %.1f tolerances)\n",
                    pair.c_str(), p.frames, p.first, p.deepest, p.depth);
      }
    }
  }
  return 0;
}
