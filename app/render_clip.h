// The frames of a clip or scene as `ovoid render` draws them, shared with the benchmark
// (bench/render_bench.cpp) so that it times what the command draws.
//
// check_clip runs anim::check_scene, the call `ovoid check` makes, over every frame of the clip
// and keeps, for the frames asked for, the world ellipsoids, the certified colliding pairs of that
// frame (anim::FrameContact) and optionally the bones; frame_scene_of turns one into a
// render::Scene: each ellipsoid in the colour of its state in the frame (colliding if it is in an
// overlapping pair, touching if only in touching pairs, else free), the contact point and normal
// of each colliding pair. clip_camera is the one camera of a run, framing the box of every
// ellipsoid over the whole clip, so that a sequence of frames does not jitter.
#pragma once

#include <optional>
#include <vector>

#include "anim/scene.h"
#include "anim/check.h"
#include "core/ellipsoid.h"
#include "render/camera.h"
#include "render/scene.h"

namespace ovoid::cli {

inline constexpr float kBonesOpacity = 0.45f;  ///< ellipsoids with bones, so the bones show
inline constexpr render::Color kBoneColor{0.15f, 0.15f, 0.15f};
inline constexpr double kMarkerFraction = 0.08;

/// What the check said about one drawn frame, and what to draw.
struct ClipFrame {
  int frame;
  std::vector<Ellipsoid> world;              ///< in the order of CheckResult::names
  std::vector<anim::FrameContact> contacts;  ///< the frame's colliding pairs
  std::vector<render::LineSegment> bones;    ///< with --bones
};

struct ClipRun {
  anim::CheckResult result;
  std::vector<ClipFrame> frames;
  Aabb bounds;  ///< every ellipsoid over every frame of the clip
  /// Contact arrows' length: kMarkerFraction × the diagonal of frame 0's box of ellipsoids (the
  /// characters' size, not the ground they cover; the same in every frame).
  double marker_length = 0;
};

/// Checks the whole clip (so that the framing and the answers do not depend on the range) and
/// keeps the frames first..last (inclusive); with `bones`, each joint–parent segment as a line.
/// fps as CheckOptions::fps (0: the scene's, else the first clip's rate).
ClipRun check_clip(const anim::Scene& scene, int first, int last, bool bones, double fps = 0.0);

/// The camera of a run: `preset` when given, else the scene's "camera" (a preset, or position +
/// target with optional up and fov, degrees), else iso; presets frame `bounds`. Throws InputError
/// naming the scene file and key for a bad camera.
render::Camera clip_camera(const anim::Scene& scene,
                           const std::optional<render::CameraPreset>& preset, const Aabb& bounds,
                           double aspect);

/// The scene of one frame: the ellipsoids whose `shown` entry is non-zero (one per name), the
/// contact markers of the colliding pairs with both ellipsoids shown (arrows of marker_length,
/// world units), with `bones` the bones and translucent ellipsoids; `camera` set.
render::Scene frame_scene_of(const ClipFrame& frame, const std::vector<char>& shown, bool bones,
                             const render::Camera& camera, double marker_length);

}  // namespace ovoid::cli
