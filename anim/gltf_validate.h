// ovoid::anim::prevalidate_gltf_file — the glTF / GLB input boundary, before assimp reads.
//
// assimp 5.2 reads a glTF's external URIs wherever they point ("/etc/passwd", "../../x"), trusts a
// GLB's chunk lengths (a JSON chunk claiming 2 GB is read for 12 s before "No suitable reader"),
// accepts animations with decreasing key times, out-of-range samplers and unknown interpolation
// modes, and recurses once per node level (a 100,000-node chain is a segfault). So a glTF file is
// checked first (issue 17):
//  - GLB (glTF 2.0 §4.4): magic 'glTF', version 2, the header's length the file size, chunks
//    8-byte headed, 4-aligned and inside the file, the first one JSON;
//  - URIs (buffers[i].uri, images[i].uri): a data: URI must be base64 (a buffer's payload length
//    consistent with its byteLength: decoded length - byteLength in 0..3); any other URI must be a
//    relative path with no scheme, not absolute, that resolves (symbolic links followed) inside the
//    asset's own folder to a regular file (no device, FIFO or folder);
//  - nodes: children valid node indices, each node the child of at most one node, no cycles, the
//    hierarchy at most kMaxGltfNodeDepth levels deep; scenes' nodes valid indices;
//  - animations: every channel's sampler and target.node valid indices, target.path known, every
//    sampler's interpolation LINEAR, STEP or CUBICSPLINE, and the key times of every sampler a
//    channel uses (its input accessor, read from the buffer) finite and strictly increasing.
// import_character (import.h) and the mesh reader (mesh_import.h) call it.
#pragma once

#include <string>

namespace ovoid::anim {

/// True when the file at path is glTF as assimp would read it: extension .gltf or .glb, or,
/// whatever its name, a file beginning with the GLB magic 'glTF' or a JSON object (after a byte
/// order mark and white space, if any): assimp reads a glTF named clip.txt.
bool is_gltf_file(const std::string& path);

/// Checks the glTF / GLB file at path (see above); does nothing for other files. Throws
/// InputError "FILE: JSON.PATH: what is wrong" (e.g. "clip.gltf: buffers[0].uri: ...",
/// "clip.gltf: animations[0] 'wave': channels[1]: sampler 7 is not an index of
/// animations[0].samplers (2 samplers)").
void prevalidate_gltf_file(const std::string& path);

}  // namespace ovoid::anim
