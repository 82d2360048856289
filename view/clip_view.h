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
// that a sequence of frames does not jitter; frame_cameras gives one camera per drawn frame, that
// one (CameraFraming::Fixed) or a camera that follows a travelling character (Follow: see
// follow_centers for the smoothing); frame_labels the words drawn on a frame (--labels).
#pragma once

#include <optional>
#include <string>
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
  /// Per frame of the whole clip (index = frame): the box of its ellipsoids and skin vertices.
  std::vector<Aabb> frame_boxes;
  /// Contact arrows' length: kMarkerFraction × the diagonal of frame 0's box of ellipsoids (the
  /// characters' size, not the ground they cover; the same in every frame).
  double marker_length = 0;
};

/// Checks the whole clip (so that the framing and the answers do not depend on the range) and
/// keeps the frames first..last (inclusive); with `bones`, each joint–parent segment as a line.
/// fps as CheckOptions::fps (0: the scene's, else the first clip's rate).
ClipRun check_clip(const anim::Scene& scene, int first, int last, bool bones, double fps = 0.0);

/// check_clip for chosen frames: the whole clip checked with `base`'s tolerance, clearance,
/// proxies and fps (its frame range and observers are replaced), keeping the frames listed.
ClipRun check_clip_keeping(const anim::Scene& scene, const std::vector<int>& keep,
                           const anim::CheckOptions& base);

/// The camera of a run: `preset` when given, else the scene's "camera" (anim::CameraSpec, checked
/// when the scene was loaded: a preset, or position + target with up and fov, degrees), else iso;
/// presets frame `bounds`.
render::Camera clip_camera(const anim::Scene& scene,
                           const std::optional<render::CameraPreset>& preset, const Aabb& bounds,
                           double aspect);

/// How the camera frames a run: once for the whole clip, or following the character.
enum class CameraFraming { Fixed, Follow };

/// "fixed" / "follow".
const char* to_string(CameraFraming framing);

/// Whether the character travels more than its size: the longest side of the box of the frame
/// boxes' centres (over the whole clip) exceeds the longest side of frame 0's box.
bool clip_travels(const ClipRun& run);

/// The default framing: Follow when the clip travels (clip_travels) and the scene does not fix
/// the camera with a position and target (anim::CameraSpec::Kind::LookAt), else Fixed.
CameraFraming default_framing(const anim::Scene& scene, const ClipRun& run);

/// Half the window of follow_centers, seconds: the camera averages the character's path over
/// 2 × this (one second), long enough to hide a walk's sway, short enough to keep up.
inline constexpr double kFollowHalfWindowSeconds = 0.5;

/// The followed centre of every frame of the clip: a centred moving average of the frame boxes'
/// centres over 2h + 1 frames, h = round(kFollowHalfWindowSeconds × fps), the path held at its
/// first and last centre beyond the clip's ends. Deterministic, no state carried between runs;
/// consecutive centres differ by (c[k+h+1] − c[k−h]) / (2h + 1) (indices clamped), so the camera
/// never moves more in a frame than the character's centre does in its largest frame step, and a
/// sway shorter than the window is averaged out.
std::vector<Eigen::Vector3d> follow_centers(const ClipRun& run, double fps);

/// The follow camera's distance from the followed centre for every frame of the clip: d[k], the
/// distance at which the preset's view (render::frame_scene_along) frames the box about frame k's
/// followed centre that holds frame k's box, smoothed by a moving maximum and then a moving
/// average over the same 2h + 1 frames as follow_centers. Every term of the average at k is a
/// maximum over a window holding k, so the result is >= d[k] (every frame's character is inside
/// the view), and consecutive distances differ by at most (max d − min d) / (2h + 1): the camera
/// comes closer to a crouch and backs off for outstretched arms, slowly.
std::vector<double> follow_distances(const anim::Scene& scene,
                                     const std::optional<render::CameraPreset>& preset,
                                     const ClipRun& run,
                                     const std::vector<Eigen::Vector3d>& followed, double aspect);

/// One camera per drawn frame (run.frames). Fixed: clip_camera for all. Follow: the direction of
/// the preset (`preset`, else the scene's, else iso), looking at the frame's follow_centers entry
/// from its follow_distances entry. A scene camera given by position and target and no `preset`:
/// that camera, fixed.
std::vector<render::Camera> frame_cameras(const anim::Scene& scene,
                                          const std::optional<render::CameraPreset>& preset,
                                          CameraFraming framing, const ClipRun& run, double aspect);

/// At most this many pairs are named on a frame (the caption counts the others).
inline constexpr int kMaxPairLabels = 8;

/// The words of one frame (render::TextLabel): the caption "TITLE · frame N · T s" at the top
/// left, and beside each contact point of the frame's pairs with both names shown (those the
/// scene's markers are drawn for) "A – B" with the depth in file units, collisions first, in the
/// order of the frame's contacts.
std::vector<render::TextLabel> frame_labels(const ClipFrame& frame, const anim::CheckResult& result,
                                            const std::vector<char>& shown,
                                            const std::string& title, int image_height);

/// Writes on a contact-sheet thumbnail: "frame N · T s" at its top left and below it the frame's
/// worst pair (the deepest collision, else the deepest contact) "A – B D UNITS".
void label_thumbnail(render::Image& thumbnail, const ClipFrame& frame,
                     const anim::CheckResult& result);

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
