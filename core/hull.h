// ovoid::convex_hull — the convex hull of a 3-D point set, through qhull.
//
// Computed by qhull's reentrant library (libqhull_r; Barber, Dobkin & Huhdanpaa, "The Quickhull
// algorithm for convex hulls", ACM TOMS 22 (1996)) with the options "Qt" (triangulated output)
// and qhull's default facet merging, which absorbs round-off: every input point lies inside the
// hull or within qhull's reported precision distance (a few ulps of the coordinates) of it. The
// hull is therefore a floating-point approximation of the exact hull; callers that need exact
// enclosure of the input (core/enclose.h, which every fit of core/fit.h ends in) check the input
// points themselves, never the hull alone.
//
// Frame and units: those of the input. Cost: O(n log n) expected.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace ovoid {

using Triangle = std::array<int, 3>;

struct ConvexHull {
  /// Indices into the input of the hull's vertices, ascending.
  std::vector<int> vertices;
  /// The hull's boundary as triangles, indices into the input, counter-clockwise seen from
  /// outside. Triangulating a merged (non-simplicial) facet can give triangles of zero area.
  std::vector<Triangle> triangles;
  double milliseconds = 0;
};

/// The convex hull of points. Preconditions: at least 4 finite points not all coplanar (see
/// validate_fit_points in core/fit_input.h). Throws InputError when qhull rejects the input (its
/// message is included).
ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points);

}  // namespace ovoid
