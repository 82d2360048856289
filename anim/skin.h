// ovoid::anim::Skin — a character's deformable surface: welded vertices, triangles, every joint
// influence, inverse bind matrices, linear blend skinning, and the regions the checker tests.
//
// What the skin holds (import_skin reads it through assimp, build_skin assembles it):
// - Vertices: every skinned and every rigid mesh of the file, welded. Two mesh vertices become one
//   when their skinning data are bit-identical: the same bind position (mesh space) and the same
//   influences (joint, inverse bind matrix and weight, in joint order). Such vertices deform to
//   the same point at every frame, so welding them changes no position; it closes the seams that
//   exporters open for UVs, normals and materials (a glTF mesh's primitives are separate assimp
//   meshes that share positions and the skin), so that faces across a seam share a vertex.
// - Influences: all of them (not only the dominant one), weights normalised to sum to one; a
//   vertex whose weights summed to more than kWeightSumTolerance away from one is reported (one
//   warning per mesh, naming the file and the mesh). A rigid mesh's vertex has one influence, its
//   owner joint (the node itself when the file has no skin, else the nearest skin bone above the
//   node, as import_character attaches it), with the node chain to that joint as its "inverse
//   bind matrix".
// - Triangles (index triples into the welded vertices); polygons are triangulated by assimp; a
//   triangle with a repeated welded vertex or collinear bind positions (exact predicate) is
//   dropped with a warning.
//
// Linear blend skinning, glTF 2.0 §3.7.3.3 ("Skinned mesh attributes"):
//   v' = Σ_j w_j · J_j · IBM_j · v
// with J_j the joint's world transform at the frame and IBM_j its inverse bind matrix (assimp's
// aiBone::mOffsetMatrix, which for glTF is the file's inverseBindMatrices entry and for FBX the
// cluster's inverse bind). Computed in double: the blended matrix Σ w_j (J_j IBM_j), then applied
// to v. FBX defines the same blend (its "linear" skinning mode).
//
// Regions (what the checker pairs): a vertex's dominant joint is the joint of its largest weight
// (the lower joint index on a tie). A triangle whose three vertices have the same dominant joint
// belongs to that joint's region. A triangle across joints — the skin of the joint between bones —
// belongs to each of its vertices' dominant joints' regions (two or three). Decision and reason:
// a crossing on the joint's skin is then reported against the bones whose skin it is (the report
// names bones, never an invented "joint region"), every triangle is tested, and the regions that
// share such faces share their vertices, so they are mesh-adjacent and never paired. Each region's
// vertices are the vertices of its triangles (they are what its bounding ellipsoid must hold).
// Mesh adjacency: two regions are adjacent when they share a vertex.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "anim/import.h"

namespace ovoid::anim {

/// Weights whose sum differs from one by more than this are reported before being normalised.
/// Dimensionless. 8-bit quantised weights (glTF allows unsigned byte weights) of four influences
/// sum to one within 4 · 0.5/255 ≈ 0.008; 0.01 leaves them silent and reports real errors.
inline constexpr double kWeightSumTolerance = 1e-2;

/// One influence of a vertex: `slot` indexes Skin::bind_slots, weight in (0, 1].
struct SkinInfluence {
  int slot = -1;
  double weight = 0.0;
};

/// A joint together with the inverse bind matrix that maps the bind (mesh) space into its frame.
/// Meshes that share a skin share their slots (deduplicated by exact value).
struct BindSlot {
  int joint = -1;                                              ///< skeleton joint index
  Eigen::Affine3d inverse_bind = Eigen::Affine3d::Identity();  ///< bind space → joint frame
};

/// The triangles of one joint's region and the vertices they use.
struct SkinRegion {
  int joint = -1;              ///< the skeleton joint (a bone) whose skin this is
  std::vector<int> triangles;  ///< indices into Skin::triangles, ascending
  std::vector<int> vertices;   ///< the vertices of those triangles, ascending, each once
  std::vector<int> adjacent;   ///< regions sharing a vertex with this one (indices, ascending)
};

struct Skin {
  std::string path;  ///< the file, for messages
  /// Welded vertices' bind positions (bind space: the mesh's own space for a skinned mesh, the
  /// owner joint's frame composed with the inverse bind for a rigid one), file units.
  std::vector<Eigen::Vector3d> bind_positions;
  /// Influences of vertex v: influences[influence_begin[v] .. influence_begin[v + 1]).
  std::vector<int> influence_begin;
  std::vector<SkinInfluence> influences;
  std::vector<BindSlot> bind_slots;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside (glTF)
  /// Triangles around vertex v: vertex_triangles[vertex_triangle_begin[v] .. [v + 1]).
  std::vector<int> vertex_triangle_begin, vertex_triangles;
  std::vector<int> dominant_joint;    ///< per vertex
  std::vector<SkinRegion> regions;    ///< ascending joint
  std::vector<int> region_of_joint;   ///< per skeleton joint: region index or -1
  std::vector<std::string> warnings;  ///< weights, degenerate triangles, morph targets

  int vertex_count() const { return static_cast<int>(bind_positions.size()); }
};

/// What build_skin assembles: meshes as the file gives them, before welding.
struct SkinMeshInput {
  std::string name;                           ///< for messages
  std::vector<Eigen::Vector3d> positions;     ///< bind space
  std::vector<std::array<int, 3>> triangles;  ///< into positions
  /// Per vertex: (slot, weight) pairs as in the file (not yet normalised; may be empty, which
  /// drops the vertex and its triangles with a warning).
  std::vector<std::vector<std::pair<int, double>>> weights;
};

/// Welds, normalises, drops degenerate triangles, finds the dominant joints, regions and their
/// adjacency. `slots` are the meshes' bind slots (indices as used in the weights). `joint_count`
/// is the skeleton's size. Warnings name `path` and the mesh.
Skin build_skin(const std::string& path, const std::vector<BindSlot>& slots,
                const std::vector<SkinMeshInput>& meshes, int joint_count);

/// The skin of the file `character` was loaded from (import_character(path)): every skinned and
/// rigid mesh as above. Throws InputError naming the file when a skin names a node that is not in
/// the skeleton, or the file cannot be read. A file without meshes gives an empty skin. Morph
/// targets are not applied; when an animation drives them, a warning says so.
Skin import_skin(const std::string& path, const Character& character);

/// Linear blend skinning of every vertex for the joints' world transforms (one per skeleton
/// joint, as forward_kinematics gives them); writes out (resized to the vertex count), file
/// units, world frame. Allocates only when out grows.
void deform(const Skin& skin, const std::vector<Eigen::Affine3d>& joint_world,
            std::vector<Eigen::Vector3d>& out);

/// The skin in the skeleton's rest pose (root_transform applied), the pose in which pairs whose
/// skin already crosses are found (skin_collide.h).
std::vector<Eigen::Vector3d> rest_positions(
    const Skin& skin, const Skeleton& skeleton,
    const Eigen::Affine3d& root_transform = Eigen::Affine3d::Identity());

}  // namespace ovoid::anim
