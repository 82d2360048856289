// ovoid::anim limits — the sizes ovoid refuses to check, one definition each.
//
// Every limit is a count a user can reach by mistake (a unit error in --fps, an ellipsoid list
// generated in a loop) whose work or memory would otherwise run away; each is checked where the
// input is read or the check is set up, with an error naming the file and what to change.
#pragma once

namespace ovoid::anim {

/// Frames in one check. At 8 µs a frame, 10^8 frames take 13 minutes; a clip of 10^9 frames is a
/// unit mistake (e.g. --fps in frames per millisecond).
inline constexpr double kMaxFrames = 1e8;

/// Ellipsoids in one scene. The pair table is quadratic in them (a byte a pair) and every pair of
/// one character is classified once in the rest pose (10,000 ellipsoids on one bone took 53 s and
/// 15 GB before this limit: docs/reliability.md).
inline constexpr int kMaxSceneEllipsoids = 10000;

/// Ellipsoids on one character (generated, fitted and extra ones together).
inline constexpr int kMaxCharacterEllipsoids = 2000;

/// Frames one `ovoid render` draws (one PNG each, and every drawn frame's poses held until the
/// contact sheet is made): `render --all --fps 1e8` on a 0.5 s clip was 3.8 GB in 16 s, then
/// std::bad_alloc (issue 17). Use --frames A:B for a part of a longer run.
inline constexpr long long kMaxRenderFrames = 10000;

/// Levels of a glTF node hierarchy (a root is level 1). assimp 5.2 and ovoid's skeleton reader
/// recurse once per level: a 100,000-node chain was a segfault (issue 17). The BVH reader's limit
/// is the same (anim/bvh.cpp).
inline constexpr long long kMaxGltfNodeDepth = 1000;

}  // namespace ovoid::anim
