// Skinned test shapes shared by the skin tests and benchmarks: meshed spheres on two bones, a
// tube on a chain of bones that bends into a square, and the subdivision of a skin (to make a
// larger character from a shared one). Positions in file units (metres by convention).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "anim/import.h"
#include "anim/skin.h"

namespace ovoid::test {

/// A UV sphere of radius r about the origin: poles (0, 0, ±r), n_rings - 1 rings of n_segments
/// vertices (both even, so there is an equator ring and the mesh is centrally symmetric exactly:
/// the coordinates of opposite vertices are exact negations, and those that are zero on the sphere
/// — the equator's z, the x and y of the azimuths 0, π/2, ... — are exactly zero). Triangles
/// counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> triangles;
};
TriangleMesh uv_sphere(double r, int n_segments, int n_rings);

/// A skinned character and its skin.
struct SkinnedShape {
  anim::Character character;
  anim::Skin skin;
};

/// Two spheres uv_sphere(r, ...), each skinned rigidly (weight 1) to its own bone: joint 0 is a
/// root without skin, joints 1 ("A") and 2 ("B") its children; A's sphere centred on joint 1,
/// B's on joint 2; in the rest pose B is 10 r along +x. Inverse bind matrices: identity.
SkinnedShape two_spheres(double r, int n_segments, int n_rings);
/// Joint world transforms with A at the origin and B's centre at `b_center`.
std::vector<Eigen::Affine3d> two_spheres_pose(const Eigen::Vector3d& b_center);

/// A tube of radius rho along +x from 0 to 4 L (open ends), on a chain root → T0 → T1 → T2 → T3
/// (bone k's joint at x = k L in the bind pose), with n_around vertices around and rings every
/// L / rings_per_segment; weights blend linearly from one bone to the next within L / 4 of each
/// joint.
SkinnedShape bent_tube(double L, double rho, int n_around, int rings_per_segment);
/// Joint world transforms with every joint between bones bent by `angle` (radians) about +z.
std::vector<Eigen::Affine3d> bent_tube_pose(double L, double angle);

/// Every triangle of `skin` split into n^2 (each edge into n parts); new vertices blend their
/// corners' bind positions and influences barycentrically; shared edges stay welded.
anim::Skin subdivide(const anim::Skin& skin, int n, int joint_count);

}  // namespace ovoid::test
