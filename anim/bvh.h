// ovoid::anim::validate_bvh — the BVH input boundary: a BVH text checked before assimp reads it.
//
// assimp's BVH importer allocates what the header declares and reads values across row ends, so
// a file reaches it only once its grammar and counts are known good: one ROOT, JOINT nesting up to
// 1000 deep, OFFSET with 3 numbers, CHANNELS with 0 to 6 known channels, End Site, MOTION with
// "Frames: N" (N >= 1) and "Frame Time: T" (T > 0), and at least N rows of exactly one finite
// decimal number per channel. import_character (import.h) calls it for every BVH file.
#pragma once

#include <string>

namespace ovoid::anim {

/// The (frames declared, motion rows present) of a BVH text; rows counts non-empty lines after
/// "Frame Time:".
struct BvhFrameCount {
  int declared = 0;
  int rows = 0;
};

/// Checks the BVH file at path and counts its frames. Throws InputError
/// "FILE:LINE: field 'NAME': what is wrong" (fields: keywords, JOINT.OFFSET.x, JOINT.Xrotation,
/// "frame K", Frames, Frame Time).
BvhFrameCount validate_bvh(const std::string& path);

}  // namespace ovoid::anim
