// The latitude–longitude polyhedra of thesis §5.2.1: the grids of figure 25, vertices on the
// ellipsoid, a closed outward-wound surface whose volume grows towards the ellipsoid's.
#include "core/polyhedron.h"

#include <catch2/catch.hpp>
#include <map>
#include <utility>

#include "core/error.h"

namespace {

const ovoid::Ellipsoid kTilted({1.0, -2.0, 0.5}, Eigen::Quaterniond(0.9, 0.2, -0.3, 0.1),
                               {3.0, 1.5, 0.75});

// Signed volume by the divergence theorem: sum of (v0 · (v1 × v2)) / 6 over the triangles,
// positive when every triangle is wound counter-clockwise seen from outside.
double signed_volume(const ovoid::Polyhedron& p) {
  double six_v = 0;
  for (const Eigen::Vector3i& t : p.triangles) {
    six_v += p.vertices[t(0)].dot(p.vertices[t(1)].cross(p.vertices[t(2)]));
  }
  return six_v / 6;
}

}  // namespace

TEST_CASE("polyhedron grids of the thesis's figure 25", "[polyhedron]") {
  const std::map<int, std::pair<int, int>> expected = {{6, {1, 4}}, {50, {4, 12}}, {170, {8, 21}}};
  for (const auto& [count, grid] : expected) {
    CAPTURE(count);
    const ovoid::PolyhedronGrid g = ovoid::polyhedron_grid(count);
    CHECK(g.rings == grid.first);
    CHECK(g.segments == grid.second);
    CHECK(2 + g.rings * g.segments == count);
  }
  CHECK_THROWS_AS(ovoid::polyhedron_grid(4), ovoid::InputError);
  CHECK_THROWS_AS(ovoid::ellipsoid_polyhedron(kTilted, {1, 2}), ovoid::InputError);
  CHECK_THROWS_AS(ovoid::ellipsoid_polyhedron(kTilted, {2, 5, 0.0, 1.0}), ovoid::InputError);
}

TEST_CASE("polyhedron vertices lie on the ellipsoid and the surface is closed", "[polyhedron]") {
  const int count = GENERATE(6, 50, 170, 402);
  CAPTURE(count);
  const ovoid::Polyhedron p = ovoid::ellipsoid_polyhedron(kTilted, ovoid::polyhedron_grid(count));
  REQUIRE(static_cast<int>(p.vertices.size()) == count);
  for (const Eigen::Vector3d& v : p.vertices)
    CHECK_THAT(kTilted.level(v), Catch::WithinAbs(1.0, 1e-12));
  // Closed: every directed edge appears once and its reverse once (a consistently wound
  // 2-manifold), and Euler's V - E + F = 2 for a sphere.
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : p.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t(k), t((k + 1) % 3)}];
  }
  for (const auto& [edge, n] : edges) {
    CHECK(n == 1);
    CHECK(edges.count({edge.second, edge.first}) == 1);
  }
  const int faces = static_cast<int>(p.triangles.size());
  CHECK(count - static_cast<int>(edges.size()) / 2 + faces == 2);
  // Outward: each face's normal points away from the centre.
  for (const Eigen::Vector3i& t : p.triangles) {
    const Eigen::Vector3d n =
        (p.vertices[t(1)] - p.vertices[t(0)]).cross(p.vertices[t(2)] - p.vertices[t(0)]);
    const Eigen::Vector3d centroid = (p.vertices[t(0)] + p.vertices[t(1)] + p.vertices[t(2)]) / 3;
    CHECK(n.dot(centroid - kTilted.center()) > 0);
  }
}

TEST_CASE("inscribed polyhedra fill more of the ellipsoid as vertices are added", "[polyhedron]") {
  // An inscribed convex polyhedron lies inside the ellipsoid, so its volume is below the
  // ellipsoid's; the octahedron's is exactly (4/3) a b c, a fraction 1/π of the ellipsoid's.
  const double ellipsoid_volume = kTilted.volume();
  double previous = 0;
  for (int count : {6, 50, 170, 402}) {
    CAPTURE(count);
    const double v =
        signed_volume(ovoid::ellipsoid_polyhedron(kTilted, ovoid::polyhedron_grid(count)));
    CHECK(v > previous);
    CHECK(v < ellipsoid_volume);
    previous = v;
  }
  const double octahedron =
      signed_volume(ovoid::ellipsoid_polyhedron(kTilted, ovoid::polyhedron_grid(6)));
  CHECK_THAT(octahedron, Catch::WithinRel(4.0 / 3.0 * 3.0 * 1.5 * 0.75, 1e-12));
  CHECK(previous > 0.95 * ellipsoid_volume);
}
