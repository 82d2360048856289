// ovoid::anim::read_off, read_ascii_ply — OFF and ASCII PLY vertices and faces, read in double.
//
// assimp 5.2 keeps vertices in single precision (aiVector3D is float): a unit tetrahedron written
// at x = 1e6 came back rounded by up to 0.06 (its MVEE did not hold a vertex as written, q = 1.08),
// at 1e8 its vertices merged ("the file has no triangles"), at 1e15 into one point (issue 17).
// `ovoid fit` reads these formats here instead, as it reads OBJ (obj_mesh.h): every coordinate
// with strtod (correctly rounded), every face as its vertex indices. OFF: the optional keyword
// (OFF, COFF, NOFF, ...), the counts, one vertex a line (x y z first; colours after are ignored),
// one face a line (n i1 ... in); '#' starts a comment. ASCII PLY: the header's elements in order,
// the vertex element's x, y, z properties (any scalar type) and the face element's
// vertex_indices (or vertex_index) list. Precondition: prevalidate_mesh_file (mesh_validate.h)
// has accepted the file (counts, list lengths and indices are checked there).
#pragma once

#include <optional>
#include <string>

#include "anim/obj_mesh.h"

namespace ovoid::anim {

/// The OFF file at path, in double. Throws InputError when it cannot be opened.
ObjMesh read_off(const std::string& path);

/// The PLY file at path, in double, when it is ASCII; nullopt for a binary PLY (its values are
/// stored in their own type, which assimp reads as written, floats included). Throws InputError
/// when it cannot be opened, or "FILE:LINE: field 'element vertex': ..." when the vertices lack a
/// scalar x, y or z (assimp 5.2 leaked its scene on such a file: fuzz_mesh).
std::optional<ObjMesh> read_ascii_ply(const std::string& path);

}  // namespace ovoid::anim
