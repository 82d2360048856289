// ovoid::anim::import_mesh — static triangle meshes from files, through assimp, for fitting.
//
// Reads any format assimp 5.2 reads; the project tests .obj .ply .stl .3ds .gltf/.glb .fbx .dae
// .x .ase. Polygons are triangulated (aiProcess_Triangulate); points and lines are dropped. Each
// mesh is placed by its node's transform (the product of the transforms from the root down; a
// mesh used by several nodes appears once per node), in double precision, in the file's units.
// Vertices are welded by exact equality of their placed coordinates (assimp splits them per face
// corner wherever normals or texture coordinates differ), and triangles that welding makes
// degenerate (two equal corners) are dropped. Vertices no triangle uses are kept where assimp
// keeps them, so the fits enclose every vertex the file's meshes hold.
//
// OBJ, OFF and ASCII PLY are read by import_mesh in double from the text (anim/obj_mesh.h,
// anim/ply_off_mesh.h), not through assimp's single precision: the vertices are those the file
// writes, and polygons become triangle fans. (import_mesh_parts still reads them through assimp.)
// Where a mesh goes through assimp's single precision, a vertex whose float rounding (|x| 2^-24)
// is more than 1e-4 of the mesh's size (its box's diagonal) is an error: "FILE: vertices up to X
// from the origin in a mesh S across: assimp reads this format in single precision ...".
//
// Errors (InputError, the message begins with the path): unreadable or unparsable file (assimp's
// message), PLY/OFF/OBJ headers, counts and indices the file does not back
// (prevalidate_mesh_file, anim/mesh_validate.h), a face index past its mesh's vertices, no
// triangles, a non-finite vertex ("mesh 'NAME' vertex K: coordinate is not finite (got X Y Z)", K
// counting assimp's vertices of that mesh, which split the file's per corner; for OBJ "vertex K",
// the file's "v" lines counted from 0).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/hull.h"

namespace ovoid::anim {

struct ImportedMesh {
  /// The file name for a merged import; "NODE/MESH" (node and mesh names) for a part.
  std::string name;
  /// Welded vertices, node transforms applied, in the file's units.
  std::vector<Eigen::Vector3d> vertices;
  /// Triangles as indices into vertices, in the file's winding.
  std::vector<ovoid::Triangle> triangles;
  int corners_welded = 0;      ///< vertices removed by welding
  int degenerate_dropped = 0;  ///< triangles dropped because welding merged two of their corners
};

/// Every mesh of the file, merged into one (welded across meshes too).
ImportedMesh import_mesh(const std::string& path);

/// One ImportedMesh per (node, mesh) placement, in depth-first node order; each is welded on its
/// own.
std::vector<ImportedMesh> import_mesh_parts(const std::string& path);

}  // namespace ovoid::anim
