// Camera presets that frame a scene: the bounding box of everything drawn, seen from a named side
// with the whole bounding sphere inside the view.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "render/scene.h"

namespace ovoid::render {

/// front: from +z looking towards -z; side: from +x; top: from +y (up = -z); iso: from
/// (+x, +y, +z) at about 35° elevation, the default.
enum class CameraPreset { Front, Side, Top, Iso };

const char* to_string(CameraPreset preset);
std::optional<CameraPreset> parse_camera_preset(const std::string& name);
/// "front, side, top, iso" for help texts and error messages.
const char* camera_preset_names();

/// The axis-aligned box of every ellipsoid, mesh vertex, marker, plane square and line of the
/// scene, world units. Empty scenes give the unit box about the origin.
Aabb scene_bounds(const Scene& scene);

/// A camera (30° vertical field of view) looking at the centre of the scene's box from the
/// preset's direction, just far enough that the eight corners of the box project inside the view
/// (aspect = width / height), then 8 % farther as a margin.
Camera frame_scene(const Scene& scene, CameraPreset preset, double aspect);

/// The same framing from any direction (from the scene's centre towards the eye, need not be
/// unit) with the given up vector (not parallel to it).
Camera frame_scene_along(const Scene& scene, const Eigen::Vector3d& direction,
                         const Eigen::Vector3d& up, double aspect);

}  // namespace ovoid::render
