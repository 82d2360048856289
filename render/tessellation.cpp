#include "render/tessellation.h"

#include <cmath>

#include "core/constant.h"

namespace ovoid::render {
namespace {

Eigen::Vector3f on_sphere(double longitude, double latitude) {
  return Eigen::Vector3d(std::cos(latitude) * std::cos(longitude), std::sin(latitude),
                         -std::cos(latitude) * std::sin(longitude))
      .cast<float>();
}

}  // namespace

ShapeMesh unit_sphere(int slices, int stacks) {
  ShapeMesh m;
  // Latitude from -π/2 (i = 0) to π/2 (i = stacks); y is the polar axis.
  for (int i = 0; i <= stacks; ++i) {
    const double latitude = -kPi / 2 + kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const Eigen::Vector3f p = on_sphere(2 * kPi * j / slices, latitude);
      m.positions.push_back(p);
      m.normals.push_back(p);
    }
  }
  const auto at = [slices](int i, int j) { return static_cast<unsigned>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const unsigned a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      if (i > 0) m.indices.insert(m.indices.end(), {a, b, c});
      if (i + 1 < stacks) m.indices.insert(m.indices.end(), {a, c, d});
    }
  }
  return m;
}

std::vector<Eigen::Vector3f> unit_sphere_wire(int latitudes, int meridians, int samples) {
  std::vector<Eigen::Vector3f> lines;
  for (int i = 1; i <= latitudes; ++i) {
    const double latitude = -kPi / 2 + kPi * i / (latitudes + 1);
    for (int k = 0; k < samples; ++k) {
      lines.push_back(on_sphere(2 * kPi * k / samples, latitude));
      lines.push_back(on_sphere(2 * kPi * (k + 1) / samples, latitude));
    }
  }
  for (int j = 0; j < meridians; ++j) {
    const double longitude = 2 * kPi * j / meridians;
    for (int k = 0; k < samples / 2; ++k) {
      lines.push_back(on_sphere(longitude, -kPi / 2 + 2 * kPi * k / samples));
      lines.push_back(on_sphere(longitude, -kPi / 2 + 2 * kPi * (k + 1) / samples));
    }
  }
  return lines;
}

ShapeMesh unit_arrow(int sides) {
  constexpr double kShaftRadius = 0.035, kShaftTop = 0.72, kHeadRadius = 0.09;
  ShapeMesh m;
  auto add = [&m](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    m.positions.push_back(p.cast<float>());
    m.normals.push_back(n.normalized().cast<float>());
    return static_cast<unsigned>(m.positions.size() - 1);
  };
  const double slope = kHeadRadius / (1.0 - kShaftTop);  // cone's radius per unit of height
  for (int k = 0; k < sides; ++k) {
    const double t0 = 2 * kPi * k / sides, t1 = 2 * kPi * (k + 1) / sides;
    const Eigen::Vector3d r0(std::cos(t0), std::sin(t0), 0), r1(std::cos(t1), std::sin(t1), 0);
    // Shaft side.
    const unsigned a = add(kShaftRadius * r0, r0), b = add(kShaftRadius * r1, r1);
    const unsigned c = add(kShaftRadius * r1 + Eigen::Vector3d(0, 0, kShaftTop), r1);
    const unsigned d = add(kShaftRadius * r0 + Eigen::Vector3d(0, 0, kShaftTop), r0);
    m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    // Cone underside (a ring facing -z) and cone side.
    const Eigen::Vector3d down(0, 0, -1), base(0, 0, kShaftTop);
    const unsigned e = add(base, down), f = add(base + kHeadRadius * r1, down),
                   g = add(base + kHeadRadius * r0, down);
    m.indices.insert(m.indices.end(), {e, f, g});
    const Eigen::Vector3d n0 = r0 + Eigen::Vector3d(0, 0, slope),
                          n1 = r1 + Eigen::Vector3d(0, 0, slope);
    const unsigned h = add(base + kHeadRadius * r0, n0), i = add(base + kHeadRadius * r1, n1);
    const unsigned tip = add(Eigen::Vector3d(0, 0, 1), n0 + n1);
    m.indices.insert(m.indices.end(), {h, i, tip});
  }
  return m;
}

ShapeMesh unit_square() {
  ShapeMesh m;
  for (const auto& [x, y] :
       {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}}) {
    m.positions.emplace_back(float(x), float(y), 0.0f);
    m.normals.emplace_back(0.0f, 0.0f, 1.0f);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

}  // namespace ovoid::render
