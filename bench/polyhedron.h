// Polyhedra approximating an ellipsoid (thesis §5.2.1, fig 25), for the benchmark study only.
//
// The thesis samples the superquadric parameterisation
//   x(u, v) = a1 c(v, n) c(u, e),  y(u, v) = a2 c(v, n) s(u, e),  z(u, v) = a3 s(v, n),
//   -π/2 <= v <= π/2, -π <= u < π,  c(w, m) = sgn(cos w)|cos w|^m, s(w, m) = sgn(sin w)|sin w|^m,
// on a regular (u, v) grid; with the roundness parameters n = e = 1 it is the ellipsoid itself.
// Here the grid has `rings` latitudes strictly between the poles, `segments` longitudes each, and
// the two poles: 2 + rings * segments vertices (6 = 2 + 1 * 4, 50 = 2 + 6 * 8, 170 = 2 + 12 * 14,
// the thesis's three sizes). Every vertex lies on the surface (up to rounding), so the polyhedron
// is inscribed: it can only miss collisions of the true ellipsoids, never invent them.
//
// Written in bench/ because core/ has no polyhedron generator yet; the render helper may add one
// (core/polyhedron.h) for fig 25, and this one should then give way to it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/ellipsoid.h"

namespace ovoid::bench {

struct PolyhedronGrid {
  int rings;
  int segments;
  int vertex_count() const { return 2 + rings * segments; }
};

/// The grid with the given vertex count among the thesis's three: 6, 50 or 170.
/// Throws std::invalid_argument for any other count.
PolyhedronGrid thesis_grid(int vertex_count);

/// The vertices, in world coordinates (file units), of the polyhedron inscribed in `e` on `grid`.
std::vector<Eigen::Vector3d> approximating_polyhedron(const Ellipsoid& e,
                                                      const PolyhedronGrid& grid);

}  // namespace ovoid::bench
