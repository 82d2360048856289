// A generated head-like mesh for the fitting tests and benchmarks (issue 4): a geodesic icosphere
// of frequency N (each icosahedron edge cut into N; 20 N^2 triangles, 10 N^2 + 2 vertices; N = 100
// gives 200,000 triangles, close to the thesis's 215,360-triangle skull), deformed into a head:
// an ellipsoid of semi-axes 7.5 (x, ear to ear), 11 (y, up) and 9.5 (z, forward) cm, a jaw that
// narrows toward the chin, a nose, and seeded low-frequency noise plus a small per-vertex jitter
// (so that not every vertex is on the hull). Units: cm. Deterministic for a given seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/hull.h"

namespace ovoid::assets {

struct HeadMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<ovoid::Triangle> triangles;
};

HeadMesh make_head_mesh(int frequency, std::uint32_t seed);

}  // namespace ovoid::assets
