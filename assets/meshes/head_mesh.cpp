#include "assets/meshes/head_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace ovoid::assets {

namespace {

// The 12 vertices and 20 faces of the icosahedron (counter-clockwise from outside).
const double kPhi = (1 + std::sqrt(5.0)) / 2;
const std::array<Eigen::Vector3d, 12> kIcoVertices = {
    Eigen::Vector3d(-1, kPhi, 0),  Eigen::Vector3d(1, kPhi, 0),   Eigen::Vector3d(-1, -kPhi, 0),
    Eigen::Vector3d(1, -kPhi, 0),  Eigen::Vector3d(0, -1, kPhi),  Eigen::Vector3d(0, 1, kPhi),
    Eigen::Vector3d(0, -1, -kPhi), Eigen::Vector3d(0, 1, -kPhi),  Eigen::Vector3d(kPhi, 0, -1),
    Eigen::Vector3d(kPhi, 0, 1),   Eigen::Vector3d(-kPhi, 0, -1), Eigen::Vector3d(-kPhi, 0, 1)};
const int kIcoFaces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                              {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                              {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                              {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};

// A grid point of a face is the combination (w_a A + w_b B + w_c C) / N of icosahedron vertices;
// its canonical key lists the (vertex, weight) pairs of non-zero weight by vertex, so that a point
// on an edge shared by two faces gets one key and bit-identical coordinates.
using Key = std::tuple<int, int, int, int, int, int>;

struct Noise {
  Eigen::Vector3d direction;
  double frequency, phase, amplitude;
};

}  // namespace

HeadMesh make_head_mesh(int frequency, std::uint32_t seed) {
  const int n = frequency;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<Noise> noise(12);
  for (Noise& w : noise) {
    w.direction = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)).normalized();
    w.frequency = 2 + 3 * (uniform(rng) + 1);
    w.phase = 3.14159 * uniform(rng);
    w.amplitude = 0.08 * (uniform(rng) + 1.5);
  }

  HeadMesh mesh;
  std::map<Key, int> index;
  const auto vertex = [&](std::array<std::pair<int, int>, 3> terms) {
    std::sort(terms.begin(), terms.end());
    std::array<int, 6> k{-1, 0, -1, 0, -1, 0};
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    int slot = 0;
    for (const auto& [id, weight] : terms) {
      if (weight == 0) continue;
      k[2 * slot] = id;
      k[2 * slot + 1] = weight;
      ++slot;
      p += weight * kIcoVertices[id];
    }
    const Key key{k[0], k[1], k[2], k[3], k[4], k[5]};
    const auto [it, inserted] = index.try_emplace(key, static_cast<int>(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(p.normalized());
    return it->second;
  };

  for (const auto& f : kIcoFaces) {
    // Row i (0..n) from vertex a toward b, column j toward c.
    std::vector<std::vector<int>> grid(n + 1);
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n - i; ++j)
        grid[i].push_back(vertex({{{f[0], n - i - j}, {f[1], i}, {f[2], j}}}));
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n - i; ++j) {
        mesh.triangles.push_back({grid[i][j], grid[i + 1][j], grid[i][j + 1]});
        if (j + 1 < n - i)
          mesh.triangles.push_back({grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]});
      }
    }
  }

  // Deform the unit sphere into a head (y up, z forward), in cm.
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  const Eigen::Vector3d nose_direction = Eigen::Vector3d(0, -0.05, 1).normalized();
  for (Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3d u = v;
    double radius = 1;
    for (const Noise& w : noise)
      radius += w.amplitude * 0.1 * std::sin(w.frequency * w.direction.dot(u) + w.phase);
    Eigen::Vector3d p(7.5 * u.x(), 11 * u.y(), 9.5 * u.z());
    const double below = std::max(0.0, -u.y());
    p.x() *= 1 - 0.35 * below * below;                // the jaw narrows toward the chin
    p.z() *= 1 - 0.15 * below * (u.z() < 0 ? 1 : 0);  // and the neck side is flatter
    p *= radius;
    p += 1.8 * std::exp(-(u - nose_direction).squaredNorm() / 0.012) * Eigen::Vector3d::UnitZ();
    v = p + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
  }
  return mesh;
}

}  // namespace ovoid::assets
