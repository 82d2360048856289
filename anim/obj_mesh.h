// ovoid::anim::read_obj — an OBJ file's vertices and faces, read in double from the text.
//
// assimp 5.2 reads OBJ coordinates in single precision with its own approximate parser, so an
// ellipsoid fitted to what assimp returns need not hold the vertices as the file writes them
// (1 + 3e-8 on the shared skull and cow). Fitting reads OBJ here instead: every "v x y z" line
// (strtod, correctly rounded; a fourth value or colours after it are ignored) and every "f" line's
// corners (the vertex index before any '/'; negative indices count back from the vertices so far).
// Every vertex line is kept, used by a face or not. Other statements (vt, vn, o, g, usemtl, l, p)
// are ignored. Precondition: prevalidate_mesh_file (mesh_validate.h) has accepted the file.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ovoid::anim {

struct ObjMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< in file order, as written (double)
  std::vector<std::vector<int>> faces;    ///< 0-based vertex indices, in the file's winding
};

/// Reads the OBJ text of the file at path. Throws InputError when it cannot be opened.
ObjMesh read_obj(const std::string& path);

}  // namespace ovoid::anim
