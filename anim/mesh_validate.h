// ovoid::anim::prevalidate_mesh_file — the PLY, OFF and OBJ input boundary, before assimp reads.
//
// assimp reserves and loops over what a header declares and reports bad indices without a line,
// so the text formats ovoid fits are checked first: a PLY header's element counts against the data
// lines (ASCII) or bytes (binary) after end_header, an OFF header's vertex and face counts against
// the lines after it, and an OBJ file's vertex lines (three numbers) and face corners (indices of
// vertices the file defines). import_mesh (mesh_import.h) and import_character (import.h) call it.
#pragma once

#include <string>

namespace ovoid::anim {

/// Checks the file at path when its extension is .ply, .off or .obj, or when assimp knows no
/// importer for its extension (none, .txt) and the content is one of those formats, as assimp's
/// detection by content would read it (other files: nothing). Throws InputError
/// "FILE:LINE: field 'element vertex': ..." naming the line and field at fault.
void prevalidate_mesh_file(const std::string& path);

}  // namespace ovoid::anim
