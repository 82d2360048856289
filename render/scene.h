// ovoid::render::Scene — what the renderer draws, as plain data in world coordinates.
//
// World units are whatever the caller's are (file units); +y is up for the camera presets. Colours
// are linear RGB in [0, 1] written to the image as they are (no gamma). Nothing here knows clips,
// rigs or files: app/ builds scenes from those.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/ellipsoid.h"
#include "render/image.h"

namespace ovoid::render {

struct Color {
  float r, g, b;
};

/// The state of an ellipsoid in a check: free (no contact), touching, colliding (overlapping).
enum class ContactState { Free, Touching, Colliding };

/// Blue-grey, amber, red: the colours every command uses for the three states.
Color state_color(ContactState state);
inline constexpr Color kBackground{1.0f, 1.0f, 1.0f};
inline constexpr Color kMarkerColor{0.1f, 0.1f, 0.1f};
inline constexpr Color kPlaneColor{0.3f, 0.75f, 0.35f};
inline constexpr Color kMeshColor{0.78f, 0.76f, 0.72f};

/// The image of the unit sphere under x -> center + rotation · diag(radii) · x.
struct EllipsoidShape {
  Eigen::Vector3d center;
  Eigen::Matrix3d rotation;  ///< orthonormal, columns = the ellipsoid's axes in world coordinates
  Eigen::Vector3d radii;     ///< > 0, world units
  Color color;
  float opacity = 1.0f;    ///< 1 opaque; below 1 drawn translucent after all opaque geometry
  bool wireframe = false;  ///< latitude and longitude lines instead of a shaded surface
};

/// The shape of a core ellipsoid (its rotation normalised).
EllipsoidShape shape_of(const Ellipsoid& e, Color color, float opacity = 1.0f,
                        bool wireframe = false);

/// Triangles wound counter-clockwise seen from outside (both sides are lit).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  Color color = kMeshColor;
  float opacity = 1.0f;
  bool flat = false;  ///< one normal per face (polyhedra) instead of smoothed vertex normals
};

/// A contact point drawn as a small ball with an arrow along its normal.
struct ContactMarker {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;  ///< need not be unit; the arrow points along it
  double length;           ///< arrow length in world units (the ball's radius is length / 8)
  Color color = kMarkerColor;
};

/// The plane normal · x = offset drawn as a translucent square of half side half_size centred at
/// the projection of `near` onto the plane.
struct PlaneShape {
  Eigen::Vector3d normal;  ///< need not be unit (offset is for the unit normal)
  double offset;
  Eigen::Vector3d near;
  double half_size;
  Color color = kPlaneColor;
  float opacity = 0.35f;
};

/// A one-pixel line segment (scaled with the supersampling), unlit.
struct LineSegment {
  Eigen::Vector3d a, b;
  Color color;
};

/// Words over the picture (render/text.h), painted after the GL read-back.
struct TextLabel {
  std::string text;  ///< UTF-8, one line
  /// A world point: the text goes just right of and above its projection, moved down past the
  /// labels before it that it would overlap; absent: the text's top left is at `pixel`.
  std::optional<Eigen::Vector3d> anchor;
  Eigen::Vector2i pixel{0, 0};  ///< image pixels, x right, y down
  Color color = kMarkerColor;
};

/// A perspective camera; up need not be orthogonal to the view direction.
struct Camera {
  Eigen::Vector3d eye, target, up;
  double fov_y_degrees = 30.0;
};

struct Scene {
  Color background = kBackground;
  std::vector<EllipsoidShape> ellipsoids;
  std::vector<TriangleMesh> meshes;
  std::vector<ContactMarker> markers;
  std::vector<PlaneShape> planes;
  std::vector<LineSegment> lines;
  /// Markers are drawn last over a cleared depth buffer, so contact points inside overlapping
  /// ellipsoids stay visible.
  bool markers_on_top = true;
  /// A text-free legend: one square swatch per colour, in a column at the top left of the image
  /// (side 1/16 of the image height, dark outline), painted over the rendered pixels.
  std::vector<Color> legend;
  /// Words beside the legend's swatches (legend_labels[k] beside legend[k]; missing or empty
  /// ones leave the swatch alone). Empty: the legend is swatches only, as before words existed.
  std::vector<std::string> legend_labels;
  /// Text over the picture (clip name, frame, pair names at their contact points), painted last.
  /// Empty: no font is loaded and the image is the same bytes as without text.
  std::vector<TextLabel> labels;
  /// Absent: the renderer frames the scene with the default preset (render/camera.h).
  std::optional<Camera> camera;
};

/// Everything of `from` added to `into` (background and camera kept from `into`; legend colours
/// already in `into` not repeated).
Scene merged(Scene into, const Scene& from);

/// Checks that every value of `scene` can be drawn (finite, radii > 0, triangle indices in
/// range, plane normals non-zero); throws InputError "render scene: field 'X' ..." otherwise.
void validate_scene(const Scene& scene);

/// Paints the legend's swatches into the image's top left corner (render.h, Scene::legend):
/// squares of side h/16 (at least 4 px) with a one-pixel dark outline, spaced by a third of
/// their side; those that do not fit are left out.
/// With words: each non-empty legend_labels[k] written right of swatch k, its height 3/4 of the
/// swatch's side (render/text.h; loads the font only when a word is drawn).
void paint_legend(Image& image, const std::vector<Color>& legend,
                  const std::vector<std::string>& legend_labels = {});

/// Paints the labels (Scene::labels) in order: anchored ones at their projection through
/// view_projection (world to OpenGL clip coordinates, render/view.h), those behind the eye left
/// out; text height label_pixel_height(image height). Loads the font only when there is a label.
void paint_labels(Image& image, const std::vector<TextLabel>& labels,
                  const Eigen::Matrix4d& view_projection);

}  // namespace ovoid::render
