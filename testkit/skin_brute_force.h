// The skin's answer by brute force, for tests and benchmarks: every region pair, every triangle
// pair, no culling, no tree, no ellipsoid — and its own triangle–triangle test, written here on
// CGAL's exact orientation predicates (not CGAL::do_intersect, which the checker uses):
//   Two closed, non-degenerate triangles intersect iff an edge of one meets the other (if their
//   planes differ the intersection is a segment of the line of the planes, whose end points lie
//   on edges of one or the other; if they are coplanar, one containing the other puts an edge of
//   the smaller inside the larger). A segment pq meets a triangle abc iff, with o_x the
//   orientation of (a, b, c, x): not o_p = o_q != 0, and either o_p = o_q = 0 and the coplanar
//   test (projected on the axis plane where abc's normal is largest: an end point in the
//   triangle or the segment crossing an edge, every orientation exact) says so, or the three
//   orientations (p, q, a, b), (p, q, b, c), (p, q, c, a) have no two opposite signs (the line
//   pq passes through the closed triangle, at a point the segment holds).
// Triangles sharing a welded vertex are not an intersection; a triangle whose corners are
// collinear at the frame (exact) is not tested — both as in the checker.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "anim/import.h"
#include "anim/skin.h"

namespace ovoid::test {

/// The brute force's own closed triangle–triangle test (see above).
bool triangles_intersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                         const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                         const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

/// Whether any triangle of region a meets any triangle of region b (every pair tested).
bool regions_intersect_brute_force(const anim::Skin& skin,
                                   const std::vector<Eigen::Vector3d>& positions, int a, int b);

/// Whether any triangle of region a of skin_a (at positions xa) meets any triangle of region b of
/// another skin (two characters: no vertex is shared). Every triangle pair whose exact bounding
/// boxes (the corners' coordinates' min and max, no rounding) overlap is tested; no ellipsoid,
/// no tree.
bool regions_intersect_brute_force(const anim::Skin& skin_a, const std::vector<Eigen::Vector3d>& xa,
                                   int a, const anim::Skin& skin_b,
                                   const std::vector<Eigen::Vector3d>& xb, int b);

struct BruteForceSkin {
  std::vector<std::pair<int, int>> checked;  ///< region pairs a < b never skipped
  /// Skipped pairs with the checker's reason words ("parent-child", "mesh-adjacent", "fingers of
  /// one hand", "intersecting in the rest pose"), computed here from their definitions.
  std::vector<std::pair<std::pair<int, int>, std::string>> skipped;
};

/// The pairs, by the definitions of skin_check.h, with the rest-pose test by brute force.
BruteForceSkin brute_force_pairs(const anim::Character& character, const anim::Skin& skin);

/// The checked pairs whose triangles intersect at `positions`, ascending.
std::vector<std::pair<int, int>> brute_force_hits(const anim::Skin& skin,
                                                  const std::vector<Eigen::Vector3d>& positions,
                                                  const std::vector<std::pair<int, int>>& checked);

}  // namespace ovoid::test
