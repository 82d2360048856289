// ovoid::anim::RegionTree and intersect_regions — a skin region's triangles in a bounding-volume
// tree, refitted per frame, and the exact intersection test of two regions.
//
// The tree (Ericson, Real-Time Collision Detection (2005), §6.2 and §6.5.2): a binary tree of
// axis-aligned boxes, built once on the rest pose by median split of the triangle centroids
// along the box's longest axis (at most kTreeLeafSize triangles a leaf), and refitted bottom-up at
// every frame from the deformed vertices; topology is never rebuilt (skin moves coherently, so the
// boxes stay tight enough). A box is the min and max of vertex coordinates, which is exact, and a
// triangle lies in the box of its corners, so pruning by box overlap (closed boxes) never drops
// an intersecting pair.
//
// intersect_regions descends both trees together (§6.3.2, "descend the larger") and tests the
// triangle pairs of overlapping leaves with CGAL's exact predicates (CGAL 5.5,
// Exact_predicates_inexact_constructions_kernel, CGAL::do_intersect(Triangle_3, Triangle_3):
// closed triangles, so touching counts as intersecting). Triangles that share a welded vertex
// are never an intersection.
//
// Depth (file units; a documented estimate, not an exact penetration depth): from every vertex
// of A's intersecting triangles, flood A's vertices (through A's edges) that lie behind B's
// surface — behind means (x - p)·n < 0 for p the closest point of B's triangles to x (Ericson
// §5.1.5) and n the angle-weighted pseudo-normal there (Bærentzen & Aanæs, IEEE TVCG 11(3), 2005:
// the face's normal inside a face, the sum of its faces' normals on an edge, their angle-weighted
// sum at a vertex, over the whole skin's triangles), the normals oriented by the triangles'
// winding (counter-clockwise seen from outside, glTF 2.0 §3.7.2.1); the depth of A in B is the
// largest |x - p| over the
// flooded vertices. The same from B into A; depth is the larger of the two. For two spheres of
// radius r whose centres are d < 2r apart it is 2r - d up to the meshes' sagitta (tested). It is
// zero for a crossing of two surfaces whose vertices all stay outside (grazing contact), and it
// needs consistently outward windings (a flipped mesh measures its outside as inside).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "anim/skin.h"

namespace ovoid::anim {

/// Triangles per leaf at most (4: a leaf pair costs at most 16 triangle tests).
inline constexpr int kTreeLeafSize = 4;

struct RegionTree {
  struct Node {
    Eigen::AlignedBox3d box;
    int left = -1, right = -1;  ///< children (both -1 for a leaf); children after their parent
    int begin = 0, end = 0;     ///< leaf: its triangles are triangles[begin .. end)
  };
  int region = -1;
  std::vector<Node> nodes;     ///< nodes[0] is the root; empty for a region without triangles
  std::vector<int> triangles;  ///< Skin::triangles indices in leaf order
  /// The region's vertices (SkinRegion::vertices) and their neighbours along the region's edges
  /// (CSR: neighbours[neighbour_begin[i] .. neighbour_begin[i + 1]) are global vertex indices).
  std::vector<int> vertices, neighbour_begin, neighbours;
};

/// Builds the tree of region `region` of `skin` on `positions` (any pose: the rest pose).
RegionTree build_region_tree(const Skin& skin, int region,
                             const std::vector<Eigen::Vector3d>& positions);

/// Recomputes every box from `positions` (the frame's deformed skin).
void refit(RegionTree& tree, const Skin& skin, const std::vector<Eigen::Vector3d>& positions);

struct SkinPairResult {
  bool intersects = false;
  /// A point of the first intersecting triangle pair found (the midpoint of their intersection
  /// segment, computed in double), world frame, file units; zero when !intersects.
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();
  double depth = 0.0;          ///< file units (see the header comment); 0 when !intersects
  int intersecting_pairs = 0;  ///< triangle pairs found intersecting (all when !first_only)
  long triangle_tests = 0;     ///< exact triangle–triangle tests made
};

/// Whether the triangles of two regions intersect, with contact and depth. The trees must be
/// refitted on `positions`. first_only: stop at the first intersecting pair (no depth; the
/// contact is that pair's).
SkinPairResult intersect_regions(const RegionTree& a, const RegionTree& b, const Skin& skin,
                                 const std::vector<Eigen::Vector3d>& positions,
                                 bool first_only = false);

/// A region of one skin at a frame: its tree (refitted on `positions`), the skin and its deformed
/// vertices.
struct RegionOnSkin {
  const RegionTree& tree;
  const Skin& skin;
  const std::vector<Eigen::Vector3d>& positions;
};

/// The same for regions of two different skins (two characters): no triangle pair shares a
/// vertex, so every pair is tested; the depth floods each region behind the other's surface as
/// above, each on its own skin's pseudo-normals.
SkinPairResult intersect_regions(const RegionOnSkin& a, const RegionOnSkin& b,
                                 bool first_only = false);

/// The closest point of the tree's triangles to x and the angle-weighted pseudo-normal there
/// (not normalised; see above), by Ericson §5.1.5 per triangle with box pruning. Precondition:
/// the tree has triangles.
struct ClosestOnRegion {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  double squared_distance;
};
ClosestOnRegion closest_on_region(const RegionTree& tree, const Skin& skin,
                                  const std::vector<Eigen::Vector3d>& positions,
                                  const Eigen::Vector3d& x);

}  // namespace ovoid::anim
