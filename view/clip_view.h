// ovoid::view — the frames of a clip or scene as `ovoid render` draws them: the glue between
// anim/ (the answers of `ovoid check`) and render/ (plain scenes), below app/ so that the command
// and the benchmark (bench/render_bench.cpp) share it and the benchmark times what the command
// draws without including app/.
//
// check_clip runs anim::check_scene, the call `ovoid check` makes, over every frame of the clip
// and keeps, for the frames asked for, the world ellipsoids, the certified colliding pairs of that
// frame (anim::FrameContact) and optionally the bones; frame_scene_of turns one into a
// render::Scene: each ellipsoid in the colour of its state in the frame (colliding if it is in an
// overlapping pair, touching if only in touching pairs, else free), the contact point and normal
// of each colliding pair; a character answered on its skin is drawn as its deformed skin
// (ClipFrame::skins), each triangle in the worse state of its vertices' regions. clip_camera is
// the one camera of a run, framing the box of every ellipsoid (and skin) over the whole clip, so
// that a sequence of frames does not jitter.
#pragma once

#include <optional>
#include <vector>

#include "anim/check.h"
#include "anim/scene.h"
#include "core/ellipsoid.h"
#include "render/camera.h"
#include "render/scene.h"

namespace ovoid::view {

inline constexpr float kBonesOpacity = 0.45f;  ///< ellipsoids with bones, so the bones show
inline constexpr render::Color kBoneColor{0.15f, 0.15f, 0.15f};
inline constexpr double kMarkerFraction = 0.08;

inline constexpr float kSkinEllipsoidOpacity = 0.3f;  ///< ellipsoids over a skin (--ellipsoids)

/// A skinned character's deformed skin at a frame (anim::SkinFrameView, copied).
struct ClipSkin {
  std::vector<Eigen::Vector3d> positions;  ///< world, file units
  std::vector<Eigen::Vector3i> triangles;  ///< into positions
  std::vector<int> vertex_names;           ///< per vertex: its region's name index, or -1
};

/// What the check said about one drawn frame, and what to draw.
struct ClipFrame {
  int frame;
  std::vector<Ellipsoid> world;              ///< in the order of CheckResult::names
  std::vector<anim::FrameContact> contacts;  ///< the frame's colliding pairs
  std::vector<render::LineSegment> bones;    ///< with --bones
  std::vector<ClipSkin> skins;               ///< characters answered on their skin
};

struct ClipRun {
  anim::CheckResult result;
  std::vector<ClipFrame> frames;
  Aabb bounds;  ///< every ellipsoid and every skin vertex over every frame of the clip
  /// Contact arrows' length: kMarkerFraction × the diagonal of frame 0's box of ellipsoids (the
  /// characters' size, not the ground they cover; the same in every frame).
  double marker_length = 0;
};

/// Checks the whole clip (so that the framing and the answers do not depend on the range) and
/// keeps the frames first..last (inclusive); with `bones`, each joint–parent segment as a line.
/// fps as CheckOptions::fps (0: the scene's, else the first clip's rate).
ClipRun check_clip(const anim::Scene& scene, int first, int last, bool bones, double fps = 0.0);

/// The camera of a run: `preset` when given, else the scene's "camera" (anim::CameraSpec, checked
/// when the scene was loaded: a preset, or position + target with up and fov, degrees), else iso;
/// presets frame `bounds`.
render::Camera clip_camera(const anim::Scene& scene,
                           const std::optional<render::CameraPreset>& preset, const Aabb& bounds,
                           double aspect);

/// The scene of one frame: each skin (ClipFrame::skins) shaded, a triangle red when one of its
/// vertices' regions is in a collision that frame, else amber when one is in a contact, else
/// neutral (render::kMeshColor), only the triangles with a vertex on a region whose `shown` entry
/// is non-zero; the ellipsoids whose `shown` entry is non-zero (one per name),
/// except those of a skin's regions, which are drawn only with `ellipsoids` (translucent); the
/// contact markers of the colliding pairs with both names shown (arrows of marker_length, world
/// units); with `bones` the bones, translucent ellipsoids and skins; `camera` set.
render::Scene frame_scene_of(const ClipFrame& frame, const std::vector<char>& shown, bool bones,
                             const render::Camera& camera, double marker_length,
                             bool ellipsoids = false);

}  // namespace ovoid::view
