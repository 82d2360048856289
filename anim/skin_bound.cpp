#include "anim/skin_bound.h"

#include <algorithm>
#include <cmath>

#include "core/enclose.h"

namespace ovoid::anim {

RegionBound bound_region(const Ellipsoid& placed, const SkinRegion& region,
                         const std::vector<Eigen::Vector3d>& positions) {
  Ellipsoid e = placed;
  const Eigen::Vector3d& r = placed.radii();
  const double floor = r.maxCoeff() / kMaxBoundAspect;
  if (r.minCoeff() < floor) e = Ellipsoid(placed.center(), placed.orientation(), r.cwiseMax(floor));
  double max_level = 0;
  for (int v : region.vertices) max_level = std::max(max_level, e.level(positions[v]));
  const double b = level_error_bound(e);
  if (max_level <= 1 / (1 + b)) return {e, 1.0, max_level};
  const double k = std::sqrt(max_level * (1 + b)) * (1 + 8 * kUnitRoundoff);
  return {Ellipsoid(e.center(), e.orientation(), e.radii() * k), k, max_level};
}

std::vector<RigEllipsoid> region_ellipsoids(const Skin& skin, const Skeleton& skeleton,
                                            const Rig& rig) {
  std::vector<int> count(skeleton.size(), 0), index(skeleton.size(), -1);
  for (int i = 0; i < static_cast<int>(rig.ellipsoids.size()); ++i) {
    ++count[rig.ellipsoids[i].joint];
    index[rig.ellipsoids[i].joint] = i;
  }
  const std::vector<Eigen::Affine3d> rest = forward_kinematics(skeleton, rest_pose(skeleton));
  const std::vector<Eigen::Vector3d> positions = rest_positions(skin, skeleton);
  std::vector<RigEllipsoid> out;
  for (const SkinRegion& region : skin.regions) {
    if (count[region.joint] == 1) {
      out.push_back(rig.ellipsoids[index[region.joint]]);
      continue;
    }
    const Eigen::Affine3d to_joint = rest[region.joint].inverse();
    Eigen::AlignedBox3d box;
    for (int v : region.vertices) box.extend(to_joint * positions[v]);
    RigEllipsoid e;
    e.name = skeleton.joints[region.joint].name;
    e.joint = region.joint;
    e.center = box.center();
    double radius = 0;
    for (int v : region.vertices)
      radius = std::max(radius, (to_joint * positions[v] - e.center).norm());
    // A positive radius for a region of coincident points (grown per frame as needed).
    e.radii = Eigen::Vector3d::Constant(std::max(radius, 1e-9 * (1 + e.center.norm())));
    out.push_back(e);
  }
  return out;
}

}  // namespace ovoid::anim
