// ovoid::ellipsoid_polyhedron — a regular polyhedron inscribed in an ellipsoid.
//
// Thesis §5.2.1 (figure 25) approximates each ellipsoid by a polyhedron whose vertices lie on the
// superquadric surface
//   x(u, v) = a1 c(v, n) c(u, e),  y(u, v) = a2 c(v, n) s(u, e),  z(u, v) = a3 s(v, n),
//   -π/2 <= v <= π/2,  -π <= u < π,
// with c(w, m) = sign(cos w)|cos w|^m, s(w, m) = sign(sin w)|sin w|^m; n = e = 1 is the ellipsoid.
// The vertices are a latitude–longitude grid: the two poles v = ±π/2 and `rings` circles of
// latitude v_i = -π/2 + iπ/(rings + 1), each with `segments` vertices u_j = -π + 2πj/segments,
// so vertex_count = 2 + rings · segments. The faces are the pole fans and the quads between
// neighbouring rings, each split into two triangles, all wound counter-clockwise seen from outside.
//
// Frame and units: the grid is built in the ellipsoid's own frame (axes = its semi-axes) and placed
// in world coordinates by its rotation and centre, in the ellipsoid's file units. With n = e = 1
// every vertex lies on the ellipsoid (to rounding) and the polyhedron, convex, lies inside it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/ellipsoid.h"

namespace ovoid {

struct Polyhedron {
  std::vector<Eigen::Vector3d> vertices;   ///< world coordinates, file units
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices, counter-clockwise outside
};

/// The grid's shape: rings >= 1 circles of latitude, segments >= 3 vertices on each, and the
/// superquadric roundness exponents (1, 1 = the ellipsoid itself; > 0).
struct PolyhedronGrid {
  int rings;
  int segments;
  double latitude_exponent = 1.0;   ///< n
  double longitude_exponent = 1.0;  ///< e
};

/// The grid with rings · segments = vertex_count - 2 whose latitude and longitude steps are closest
/// to equal (π/(rings+1) against 2π/segments): 6 → 1 × 4 (an octahedron), 50 → 4 × 12,
/// 170 → 8 × 21 (the thesis's three polyhedra). Throws InputError when vertex_count - 2 has no
/// factorisation with segments >= 3 (vertex_count < 5).
PolyhedronGrid polyhedron_grid(int vertex_count);

/// The polyhedron of the grid placed on the ellipsoid. Throws InputError for rings < 1,
/// segments < 3 or an exponent that is not finite and > 0.
Polyhedron ellipsoid_polyhedron(const Ellipsoid& ellipsoid, const PolyhedronGrid& grid);

}  // namespace ovoid
