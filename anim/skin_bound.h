// ovoid::anim::bound_region — a region's ellipsoid grown, per frame, until it provably holds the
// region's deformed vertices.
//
// The fitted rig (rig.h) holds a bone's bind-pose vertices; blended (linear blend skinning)
// vertices leave the bone's rigid motion, and a region also holds the vertices of its joint
// faces, so at a frame the bone's ellipsoid E (placed by its joint's world transform) need not
// hold its region. bound_region scans the region's deformed vertices x and, when the largest
// level |D^-1 R^T (x - c)|^2 says a vertex may lie outside, scales the three semi-axes about the
// same centre, orientation kept, by a factor k that is certified:
//   Let L^ be the largest computed level (Ellipsoid::level) and b = level_error_bound(E) =
//   256 u r_max / r_min (core/enclose.h, derived in enclose.cpp: the exact level of every point
//   satisfies L <= L^ (1 + b) when 77 u r_max / r_min <= 1/8). If L^ <= 1 / (1 + b), E holds
//   every vertex exactly and is returned unchanged. Otherwise k = fl(sqrt(fl(L^ · (1 + b)))) ·
//   (1 + 8u) and r'_i = fl(k r_i). Five roundings stand between the exact sqrt(L^ (1 + b)) and
//   r'_i / r_i (the sum 1 + b, the product, the square root, the product by 1 + 8u — itself
//   exact, 1 + 2^-50 — and the product by r_i), each losing at most a factor (1 - u), so
//   r'_i / r_i >= sqrt(L^ (1 + b)) (1 + 8u)(1 - u)^5 >= sqrt(L) for every vertex. The grown
//   ellipsoid keeps the centre and the quaternion as written, so its exact rotation is E's, and
//   its exact level of x is at most L / min_i (r'_i / r_i)^2 <= 1: it holds every vertex by the
//   exact definition (core/ellipsoid.h).
// The growth is about the bind-fitted centre and shape; it is a certificate, not a refit, and it
// is loose only where the skin strays far from its bone. The test (tests/anim/skin_test.cpp)
// checks the claim with rational arithmetic at every frame of every shared skinned clip.
// Precondition of the bound: r_max / r_min <= kMaxBoundAspect (the smaller semi-axes are raised
// to r_max / kMaxBoundAspect first, which only enlarges the ellipsoid).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "anim/rig.h"
#include "anim/skin.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// The largest r_max / r_min bound_region works with (dimensionless; far below the 1.7e12 at
/// which the level error bound stops holding, far above any fitted limb).
inline constexpr double kMaxBoundAspect = 1e6;

struct RegionBound {
  Ellipsoid ellipsoid;     ///< world frame, file units: holds every vertex of the region, exactly
  double grow = 1.0;       ///< r' / r (1 when the placed ellipsoid already held them)
  double max_level = 0.0;  ///< the largest computed level against the placed ellipsoid
};

/// `placed`: the region's bone ellipsoid at this frame (world_ellipsoid of its RigEllipsoid);
/// positions: the deformed skin (deform), world frame.
RegionBound bound_region(const Ellipsoid& placed, const SkinRegion& region,
                         const std::vector<Eigen::Vector3d>& positions);

/// One ellipsoid per region, in its joint's frame (file units): the rig's ellipsoid for the bone
/// when it has exactly one, else (no ellipsoid, or several) the sphere about the bind-pose box
/// centre of the region's rest vertices through the farthest of them (grown per frame anyway).
std::vector<RigEllipsoid> region_ellipsoids(const Skin& skin, const Skeleton& skeleton,
                                            const Rig& rig);

}  // namespace ovoid::anim
