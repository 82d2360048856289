#include "bench/polyhedron.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ovoid::bench {

PolyhedronGrid thesis_grid(int vertex_count) {
  switch (vertex_count) {
    case 6:
      return {1, 4};
    case 50:
      return {6, 8};
    case 170:
      return {12, 14};
  }
  throw std::invalid_argument("no thesis polyhedron with " + std::to_string(vertex_count) +
                              " vertices");
}

std::vector<Eigen::Vector3d> approximating_polyhedron(const Ellipsoid& e,
                                                      const PolyhedronGrid& grid) {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<Eigen::Vector3d> local;
  local.reserve(grid.vertex_count());
  // n = e = 1: c(w, 1) = cos w and s(w, 1) = sin w, the ellipsoid's own parameterisation.
  local.emplace_back(0, 0, -1);
  for (int i = 1; i <= grid.rings; ++i) {
    const double v = -kPi / 2 + kPi * i / (grid.rings + 1);
    for (int j = 0; j < grid.segments; ++j) {
      const double u = -kPi + 2 * kPi * j / grid.segments;
      local.emplace_back(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    }
  }
  local.emplace_back(0, 0, 1);
  std::vector<Eigen::Vector3d> world;
  world.reserve(local.size());
  for (const Eigen::Vector3d& p : local) world.push_back(e.center() + e.scaled_axes() * p);
  return world;
}

}  // namespace ovoid::bench
