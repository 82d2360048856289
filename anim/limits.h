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

/// Work of one check, in units of a frame's fixed cost (sampling the clips), one ellipsoid posed
/// or one candidate pair tested: a frame costs 1 + ellipsoids + candidate pairs (+ skin region
/// pairs). A unit is 0.1-0.4 us here (CMU 131_01, 31 ellipsoids: 7.9 us a frame of about 70
/// units; one ellipsoid: 0.38 us a frame of 2), so the default is 10-40 s of checking. A 1 KB glTF
/// whose keys run to 2*10^6 s was 6*10^7 frames checked in 23 s before this limit (issue 17).
/// `ovoid check --max-work W` raises it.
inline constexpr double kMaxCheckWork = 1e8;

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

/// The range of a BVH `Frame Time` (seconds): 10^6 fps to one frame an hour. Beyond it the
/// clip's times leave what assimp's single-precision key times and ovoid's frame counts hold:
/// `Frame Time: 1e39` was read as 25 fps, `1e-300` blamed --fps, which was not given (issue 17).
inline constexpr double kMinBvhFrameTime = 1e-6;
inline constexpr double kMaxBvhFrameTime = 3600;

/// The largest magnitude of a BVH OFFSET or position channel (file units) and of a rotation
/// channel (degrees). ovoid reads BVH in double (issue 15), so 1e308 would be read; the certified
/// test's polynomials are of degree 8 or more in the lengths and overflow long before. 10^12 file
/// units is a million kilometres in metres; 10^9 degrees is 2.8 million turns.
inline constexpr double kMaxBvhLength = 1e12;
inline constexpr double kMaxBvhAngle = 1e9;
/// The range of a scene character's "scale" (a unit conversion: nanometres to metres and back).
inline constexpr double kMinCharacterScale = 1e-9;
inline constexpr double kMaxCharacterScale = 1e9;

/// Levels of a glTF node hierarchy (a root is level 1). assimp 5.2 and ovoid's skeleton reader
/// recurse once per level: a 100,000-node chain was a segfault (issue 17). The BVH reader's limit
/// is the same (anim/bvh.cpp).
inline constexpr long long kMaxGltfNodeDepth = 1000;

}  // namespace ovoid::anim
