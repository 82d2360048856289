#include "testkit/skin_shapes.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace ovoid::test {
namespace {

anim::Character chain_character(const std::vector<std::string>& names,
                                const std::vector<int>& parents,
                                const std::vector<Eigen::Vector3d>& offsets) {
  anim::Character c;
  c.path = "<generated>";
  for (size_t j = 0; j < names.size(); ++j) {
    anim::Joint joint;
    joint.name = names[j];
    joint.parent = parents[j];
    joint.rest.translation = offsets[j];
    c.skeleton.joints.push_back(joint);
  }
  c.is_bone.assign(names.size(), 1);
  c.is_bone[0] = 0;
  c.is_end_site.assign(names.size(), 0);
  c.skinned = true;
  return c;
}

/// Zero for values that are zero on the exact sphere (cos(π/2) rounds to 6e-17).
double snap(double v) {
  return std::abs(v) < 1e-15 ? 0.0 : v;
}

}  // namespace

TriangleMesh uv_sphere(double r, int n_segments, int n_rings) {
  TriangleMesh m;
  m.positions.push_back({0, 0, r});
  const double pi = std::acos(-1.0);
  for (int i = 1; i < n_rings; ++i) {
    // Ring i and ring n_rings - i are mirror images; azimuth j and j + n/2 are negations.
    const int mirror = n_rings - i;
    const int k = std::min(i, mirror);
    const double z = snap(std::cos(pi * k / n_rings)) * (i <= mirror ? 1 : -1);
    const double s = std::sin(pi * k / n_rings);
    for (int j = 0; j < n_segments; ++j) {
      const int h = j % (n_segments / 2);
      const double sign = j < n_segments / 2 ? 1 : -1;
      const double phi = 2 * pi * h / n_segments;
      m.positions.push_back(
          {r * s * snap(std::cos(phi)) * sign, r * s * snap(std::sin(phi)) * sign, r * z});
    }
  }
  m.positions.push_back({0, 0, -r});
  const int south = static_cast<int>(m.positions.size()) - 1;
  auto at = [&](int ring, int j) { return 1 + (ring - 1) * n_segments + (j % n_segments); };
  for (int j = 0; j < n_segments; ++j) {
    m.triangles.push_back({0, at(1, j), at(1, j + 1)});
    for (int i = 1; i + 1 < n_rings; ++i) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
    m.triangles.push_back({south, at(n_rings - 1, j + 1), at(n_rings - 1, j)});
  }
  return m;
}

SkinnedShape two_spheres(double r, int n_segments, int n_rings) {
  SkinnedShape s;
  s.character = chain_character(
      {"root", "A", "B"}, {-1, 0, 0},
      {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d(10 * r, 0, 0)});
  const TriangleMesh sphere = uv_sphere(r, n_segments, n_rings);
  std::vector<anim::SkinMeshInput> meshes(2);
  for (int k = 0; k < 2; ++k) {
    meshes[k].name = k == 0 ? "A" : "B";
    meshes[k].positions = sphere.positions;
    meshes[k].triangles = sphere.triangles;
    meshes[k].weights.assign(sphere.positions.size(), {{k, 1.0}});
  }
  // The slots' inverse bind matrices are identity: the sphere is modelled about its joint.
  s.skin = anim::build_skin("<two spheres>",
                            {{1, Eigen::Affine3d::Identity()}, {2, Eigen::Affine3d::Identity()}},
                            meshes, 3);
  return s;
}

std::vector<Eigen::Affine3d> two_spheres_pose(const Eigen::Vector3d& b_center) {
  Eigen::Affine3d b = Eigen::Affine3d::Identity();
  b.translation() = b_center;
  return {Eigen::Affine3d::Identity(), Eigen::Affine3d::Identity(), b};
}

SkinnedShape bent_tube(double L, double rho, int n_around, int rings_per_segment) {
  SkinnedShape s;
  s.character =
      chain_character({"root", "T0", "T1", "T2", "T3"}, {-1, 0, 1, 2, 3},
                      {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d(L, 0, 0),
                       Eigen::Vector3d(L, 0, 0), Eigen::Vector3d(L, 0, 0)});
  anim::SkinMeshInput mesh;
  mesh.name = "tube";
  const int rings = 4 * rings_per_segment + 1;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < rings; ++i) {
    const double x = 4 * L * i / (rings - 1);
    // Bone weights: bone k owns [k L, (k + 1) L]; within L / 4 of joint k (k = 1..3) the weight
    // goes linearly from bone k - 1 to bone k.
    std::vector<std::pair<int, double>> w;
    const double u = x / L;
    const int k = std::min(3, static_cast<int>(std::floor(u + 0.25)));
    const double t = u - k;  // in [-0.25, 0.75)
    if (k > 0 && t < 0.25) {
      const double a = (t + 0.25) / 0.5;  // 0 at k - 1/4, 1 at k + 1/4
      if (a < 1) w.push_back({k - 1, 1 - a});
      if (a > 0) w.push_back({k, a});
    } else {
      w.push_back({k, 1.0});
    }
    for (int j = 0; j < n_around; ++j) {
      const double phi = 2 * pi * j / n_around;
      mesh.positions.push_back({x, rho * std::cos(phi), rho * std::sin(phi)});
      mesh.weights.push_back(w);
    }
  }
  for (int i = 0; i + 1 < rings; ++i) {
    for (int j = 0; j < n_around; ++j) {
      const int a = i * n_around + j, b = i * n_around + (j + 1) % n_around;
      const int c = a + n_around, d = b + n_around;
      // Outward: the ring's angle increases about +x, the tube runs along +x.
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
  }
  std::vector<anim::BindSlot> slots;
  for (int k = 0; k < 4; ++k) {
    Eigen::Affine3d ibm = Eigen::Affine3d::Identity();
    ibm.translation() = Eigen::Vector3d(-k * L, 0, 0);
    slots.push_back({k + 1, ibm});
  }
  s.skin = anim::build_skin("<bent tube>", slots, {mesh}, 5);
  return s;
}

std::vector<Eigen::Affine3d> bent_tube_pose(double L, double angle) {
  std::vector<Eigen::Affine3d> w(5, Eigen::Affine3d::Identity());
  for (int k = 2; k < 5; ++k) {
    Eigen::Affine3d local = Eigen::Affine3d::Identity();
    local.translate(Eigen::Vector3d(L, 0, 0));
    local.rotate(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
    w[k] = w[k - 1] * local;
  }
  return w;
}

anim::Skin subdivide(const anim::Skin& skin, int n, int joint_count) {
  anim::SkinMeshInput mesh;
  mesh.name = "subdivided";
  // A new vertex is named by its corners (sorted by index) with non-zero barycentric
  // numerators, so that the two triangles of an edge make the same vertex, computed in the same
  // order (bit-identical).
  std::map<std::vector<std::pair<int, int>>, int> made;
  auto vertex = [&](const std::array<int, 3>& c, const std::array<int, 3>& b) {
    std::vector<std::pair<int, int>> key;
    for (int k = 0; k < 3; ++k)
      if (b[k] > 0) key.push_back({c[k], b[k]});
    std::sort(key.begin(), key.end());
    const std::vector<std::pair<int, int>>& cb = key;
    const auto [it, inserted] = made.emplace(key, static_cast<int>(mesh.positions.size()));
    if (!inserted) return it->second;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    std::map<int, double> w;
    for (const auto& [corner, weight] : cb) {
      if (weight == 0) continue;
      p += (static_cast<double>(weight) / n) * skin.bind_positions[corner];
      for (int k = skin.influence_begin[corner]; k < skin.influence_begin[corner + 1]; ++k)
        w[skin.influences[k].slot] += skin.influences[k].weight * weight / n;
    }
    mesh.positions.push_back(p);
    mesh.weights.emplace_back(w.begin(), w.end());
    return it->second;
  };
  for (const std::array<int, 3>& t : skin.triangles) {
    auto at = [&](int i, int j) { return vertex(t, {n - i - j, i, j}); };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < n) mesh.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
  return anim::build_skin(skin.path + " (subdivided)", skin.bind_slots, {mesh}, joint_count);
}

}  // namespace ovoid::test
