#include "render/stock_scenes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "core/constant.h"
#include "core/error.h"

namespace ovoid::render {

ContactState state_of(Relation relation) {
  switch (relation) {
    case Relation::Separated:
      return ContactState::Free;
    case Relation::Touching:
      return ContactState::Touching;
    case Relation::Overlapping:
      return ContactState::Colliding;
  }
  return ContactState::Free;
}

Scene pair_scene(const Ellipsoid& a, const Ellipsoid& b, Relation relation, const Contact& contact,
                 float opacity) {
  Scene scene;
  const Color color = state_color(state_of(relation));
  scene.ellipsoids.push_back(shape_of(a, color, opacity));
  scene.ellipsoids.push_back(shape_of(b, color, opacity));
  scene.legend.push_back(color);
  const double size = std::min(a.max_radius(), b.max_radius());
  scene.markers.push_back(ContactMarker{contact.point, contact.normal, 0.6 * size});
  if (relation == Relation::Separated) {
    scene.planes.push_back(
        PlaneShape{contact.plane.normal, contact.plane.offset, contact.point, 0.8 * size});
  }
  return scene;
}

std::vector<Ellipsoid> random_ellipsoids(int count, std::uint32_t seed, double extent,
                                         double radius) {
  if (count < 0) throw InputError("random ellipsoids: field 'count' must be >= 0");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(-extent / 2, extent / 2),
      size(0.25 * radius, radius);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::vector<Ellipsoid> ellipsoids;
  ellipsoids.reserve(count);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d center(position(rng), position(rng), position(rng));
    const Eigen::Vector3d radii(size(rng), size(rng), size(rng));
    // A normalised 4-D Gaussian is a uniformly random rotation.
    Eigen::Quaterniond q(gaussian(rng), gaussian(rng), gaussian(rng), gaussian(rng));
    if (q.norm() == 0) q = Eigen::Quaterniond::Identity();
    ellipsoids.emplace_back(center, q, radii);
  }
  return ellipsoids;
}

Scene ellipsoid_field(int count, std::uint32_t seed, double extent, double radius) {
  static constexpr std::array<Color, 6> kPalette = {{{0.45f, 0.6f, 0.8f},
                                                     {0.85f, 0.55f, 0.35f},
                                                     {0.5f, 0.75f, 0.45f},
                                                     {0.75f, 0.5f, 0.75f},
                                                     {0.9f, 0.8f, 0.35f},
                                                     {0.4f, 0.75f, 0.75f}}};
  Scene scene;
  const std::vector<Ellipsoid> ellipsoids = random_ellipsoids(count, seed, extent, radius);
  for (std::size_t i = 0; i < ellipsoids.size(); ++i) {
    scene.ellipsoids.push_back(shape_of(ellipsoids[i], kPalette[i % kPalette.size()]));
  }
  return scene;
}

TriangleMesh torus_mesh(double major, double minor, int rings, int sides) {
  TriangleMesh m;
  for (int i = 0; i < rings; ++i) {
    const double u = 2 * kPi * i / rings;
    for (int j = 0; j < sides; ++j) {
      const double v = 2 * kPi * j / sides;
      const double r = major + minor * std::cos(v);
      m.vertices.emplace_back(r * std::cos(u), minor * std::sin(v), -r * std::sin(u));
    }
  }
  const auto at = [rings, sides](int i, int j) { return (i % rings) * sides + (j % sides); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sides; ++j) {
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return m;
}

}  // namespace ovoid::render
