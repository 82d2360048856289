// ovoid::anim::import_character — skeletons and clips from files: BVH by ovoid's own reader,
// every other format through assimp.
//
// BVH (anim/bvh.h, read_bvh), recognised by content (HIERARCHY first) whatever the file's name, is
// read in double precision: the joints in file order (End Sites "EndSite_" + parent), rest =
// OFFSET, one clip "Motion" keyed at every frame (rotations composed in each joint's CHANNELS
// order, position channels replacing the OFFSET's coordinates); CRLF or CR-only line ends, a
// UTF-8 byte order mark, the frame rate read from the text (frame_rate_of: 0.0333333 is 30 fps),
// and a "Frames:" header below the number of motion rows (the header's count is kept; a warning
// says so; fewer rows than declared are an error).
//
// Other formats: glTF 2.0 (.gltf/.glb), FBX, Collada (.dae), DirectX (.x), 3ds Max ASCII (.ase)
// and the others assimp 5.2 knows. The node tree becomes the Skeleton (parents first, rest pose =
// the node transforms); every animation becomes a Clip with key times in seconds (ticks divided
// by ticks per second; assimp's 0 means 25). Synthetic roots ("$dummy_root", "<ASERoot>", FBX's
// "RootNode"/pivot nodes) are joints of the tree but never bones.
//
// Bones (the joints that carry ellipsoids): the joints a skin names when the file has skinned
// meshes; otherwise, for BVH, every joint but the end sites; otherwise the animated joints and
// the nodes that hold meshes (a rigid body per node).
//
// glTF: assimp 5.2 drops the samplers' interpolation mode. The file's own JSON is read again:
// STEP samplers are honoured (their tracks are sampled by step), CUBICSPLINE ones are sampled
// linearly through assimp's values and a warning names them.
// Errors (missing file, unreadable content, no joints) throw InputError naming the file (BVH: its
// line and field).
#pragma once

#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/skeleton.h"

namespace ovoid::anim {

/// One vertex of a skinned mesh in the bind pose, in the frame of the bone that moves it most.
struct SkinVertex {
  int joint = -1;       ///< the bone (joint index) with the largest weight on this vertex
  double weight = 0.0;  ///< that largest weight, in (0, 1]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< bone space (bone offset × mesh vertex)
};

struct Character {
  std::string path;
  Skeleton skeleton;
  std::vector<char> is_bone;      ///< per joint: carries ellipsoids
  std::vector<char> is_end_site;  ///< per joint: a BVH End Site or a leaf "Nub" (segment end only)
  std::vector<Clip> clips;        ///< every animation of the file, in file order (may be empty)
  bool is_bvh = false;
  /// The body's vertices per joint (empty for BVH and files without meshes), for per-bone fits
  /// (rig.h).
  std::vector<SkinVertex> skin;
  bool skinned = false;               ///< the file has a skin (its bones are the skin's)
  std::vector<std::string> warnings;  ///< file-level (not clip) warnings
};

/// Loads `path`. Throws InputError when the file is missing or cannot be read.
Character import_character(const std::string& path);

/// The clip named `name` (or the first clip when name is empty); a one-frame rest-pose clip when
/// the file has no animation and name is empty. Throws InputError naming the missing clip.
Clip select_clip(const Character& character, const std::string& name);

}  // namespace ovoid::anim
