#include "anim/skin_check.h"

#include <algorithm>

#include "core/classify.h"

namespace ovoid::anim {

std::vector<int> hand_roots(const Skeleton& skeleton) {
  const std::vector<std::vector<int>> children = skeleton.children();
  std::vector<int> root(skeleton.size(), -1);
  for (int j = 0; j < skeleton.size(); ++j) {
    const std::string child =
        children[j].empty() ? std::string() : skeleton.joints[children[j].front()].name;
    const BodyPart part = body_part(skeleton.joints[j].name, child);
    if (part != BodyPart::Hand && part != BodyPart::Finger && part != BodyPart::Thumb) continue;
    const int parent = skeleton.joints[j].parent;
    // Parents come first; the chain's top hangs on a non-hand joint (the forearm), which names
    // the hand: a rig whose palm segments each hang on the forearm (robot_expressive) is one hand.
    root[j] = parent < 0 ? j : root[parent] >= 0 ? root[parent] : parent;
  }
  return root;
}

SkinChecker prepare_skin_checker(const Character& character, const Rig& rig, Skin skin,
                                 bool animated) {
  SkinChecker c;
  c.skin = std::move(skin);
  const Skin& s = c.skin;
  const Skeleton& skeleton = character.skeleton;
  c.bounds = region_ellipsoids(s, skeleton, rig);
  const std::vector<Eigen::Vector3d> rest = rest_positions(s, skeleton);
  const int n = static_cast<int>(s.regions.size());
  for (int r = 0; r < n; ++r) c.trees.push_back(build_region_tree(s, r, rest));
  // The nearest ancestor joint that has a region, per region.
  std::vector<int> up(n, -1);
  for (int r = 0; r < n; ++r) {
    for (int p = skeleton.joints[s.regions[r].joint].parent; p >= 0;
         p = skeleton.joints[p].parent) {
      if (s.region_of_joint[p] >= 0) {
        up[r] = s.region_of_joint[p];
        break;
      }
    }
  }
  const std::vector<int> hand = hand_roots(skeleton);
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const int ha = hand[s.regions[a].joint], hb = hand[s.regions[b].joint];
      const std::vector<int>& adj = s.regions[a].adjacent;
      std::string reason;
      if (animated && (up[a] == b || up[b] == a)) {
        reason = "parent-child";
      } else if (std::binary_search(adj.begin(), adj.end(), b)) {
        reason = "mesh-adjacent";
      } else if (ha >= 0 && ha == hb) {
        reason = "fingers of one hand";
      } else if (animated && intersect_regions(c.trees[a], c.trees[b], s, rest, true).intersects) {
        reason = "intersecting in the rest pose";
      }
      if (reason.empty()) {
        c.pairs.push_back({a, b});
      } else {
        c.skipped.push_back({a, b, reason});
      }
    }
  }
  c.refitted_at.assign(n, -1);
  return c;
}

SkinFrameResult check_skin_frame(SkinChecker& c, const std::vector<Eigen::Affine3d>& joint_world,
                                 bool with_depth) {
  SkinFrameResult result;
  ++c.serial;
  deform(c.skin, joint_world, c.positions);
  c.world.clear();
  for (size_t r = 0; r < c.skin.regions.size(); ++r) {
    const RegionBound bound =
        bound_region(world_ellipsoid(joint_world[c.bounds[r].joint], c.bounds[r]),
                     c.skin.regions[r], c.positions);
    result.stats.grown += bound.grow > 1 ? 1 : 0;
    c.world.push_back(bound.ellipsoid);
  }
  for (const auto& [a, b] : c.pairs) {
    ++result.stats.pairs;
    if (classify(c.world[a], c.world[b]).relation == Relation::Separated) {
      ++result.stats.culled;
      continue;
    }
    ++result.stats.confirmed;
    for (int r : {a, b}) {
      if (c.refitted_at[r] != c.serial) {
        refit(c.trees[r], c.skin, c.positions);
        c.refitted_at[r] = c.serial;
      }
    }
    const SkinPairResult pair =
        intersect_regions(c.trees[a], c.trees[b], c.skin, c.positions, !with_depth);
    result.stats.triangle_tests += pair.triangle_tests;
    if (pair.intersects) result.hits.push_back({a, b, pair.contact, pair.depth, pair.normal});
  }
  return result;
}

}  // namespace ovoid::anim
