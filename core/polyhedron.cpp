#include "core/polyhedron.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/constant.h"
#include "core/error.h"

namespace ovoid {
namespace {

// The signed powers c(w, m) and s(w, m) of thesis §5.2.1.
double signed_power(double value, double exponent) {
  if (exponent == 1.0) return value;
  return std::copysign(std::pow(std::abs(value), exponent), value);
}

}  // namespace

PolyhedronGrid polyhedron_grid(int vertex_count) {
  const int cells = vertex_count - 2;
  PolyhedronGrid best{0, 0};
  double best_mismatch = std::numeric_limits<double>::infinity();
  for (int rings = 1; cells > 0 && rings <= cells / 3; ++rings) {
    if (cells % rings != 0) continue;
    const int segments = cells / rings;
    const double latitude_step = kPi / (rings + 1), longitude_step = 2 * kPi / segments;
    const double mismatch = std::abs(std::log(latitude_step / longitude_step));
    if (mismatch < best_mismatch) {
      best_mismatch = mismatch;
      best = PolyhedronGrid{rings, segments};
    }
  }
  if (best.rings == 0) {
    throw InputError("polyhedron vertex count " + std::to_string(vertex_count) +
                     ": no latitude-longitude grid (need 2 + rings * segments, segments >= 3)");
  }
  return best;
}

Polyhedron ellipsoid_polyhedron(const Ellipsoid& ellipsoid, const PolyhedronGrid& grid) {
  if (grid.rings < 1)
    throw input_error("polyhedron grid", 0, "rings", "must be >= 1", std::to_string(grid.rings));
  if (grid.segments < 3) {
    throw input_error("polyhedron grid", 0, "segments", "must be >= 3",
                      std::to_string(grid.segments));
  }
  for (double exponent : {grid.latitude_exponent, grid.longitude_exponent}) {
    if (!(std::isfinite(exponent) && exponent > 0)) {
      throw InputError("polyhedron grid: roundness exponents must be finite and > 0");
    }
  }
  const Eigen::Matrix3d& axes = ellipsoid.scaled_axes();
  const Eigen::Vector3d& center = ellipsoid.center();
  auto place = [&](double u, double v) -> Eigen::Vector3d {
    const double cv = signed_power(std::cos(v), grid.latitude_exponent);
    const Eigen::Vector3d unit(cv * signed_power(std::cos(u), grid.longitude_exponent),
                               cv * signed_power(std::sin(u), grid.longitude_exponent),
                               signed_power(std::sin(v), grid.latitude_exponent));
    return center + axes * unit;
  };

  Polyhedron p;
  const int rings = grid.rings, segments = grid.segments;
  p.vertices.reserve(2 + rings * segments);
  // Index 0: the south pole v = -π/2; then ring by ring from the south; last: the north pole.
  p.vertices.push_back(center - axes.col(2));
  for (int i = 1; i <= rings; ++i) {
    const double v = -kPi / 2 + i * kPi / (rings + 1);
    for (int j = 0; j < segments; ++j)
      p.vertices.push_back(place(-kPi + 2 * kPi * j / segments, v));
  }
  p.vertices.push_back(center + axes.col(2));
  const int north = static_cast<int>(p.vertices.size()) - 1;
  auto ring_vertex = [&](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };

  // Outward = counter-clockwise seen from outside; u increases eastwards (+x towards +y).
  for (int j = 0; j < segments; ++j)
    p.triangles.emplace_back(0, ring_vertex(1, j + 1), ring_vertex(1, j));
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const int a = ring_vertex(i, j), b = ring_vertex(i, j + 1);
      const int c = ring_vertex(i + 1, j + 1), d = ring_vertex(i + 1, j);
      p.triangles.emplace_back(a, b, c);
      p.triangles.emplace_back(a, c, d);
    }
  }
  for (int j = 0; j < segments; ++j) {
    p.triangles.emplace_back(north, ring_vertex(rings, j), ring_vertex(rings, j + 1));
  }
  return p;
}

}  // namespace ovoid
