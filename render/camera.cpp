#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include "core/constant.h"

namespace ovoid::render {
namespace {

constexpr double kFrameMargin = 1.08;  // the box's corners stay this far inside the view's edges

void grow(Aabb& box, bool& empty, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  if (empty) {
    box = {lo, hi};
    empty = false;
  } else {
    box.min = box.min.cwiseMin(lo);
    box.max = box.max.cwiseMax(hi);
  }
}

}  // namespace

const char* to_string(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Front:
      return "front";
    case CameraPreset::Side:
      return "side";
    case CameraPreset::Top:
      return "top";
    case CameraPreset::Iso:
      return "iso";
  }
  return "?";
}

std::optional<CameraPreset> parse_camera_preset(const std::string& name) {
  for (CameraPreset p :
       {CameraPreset::Front, CameraPreset::Side, CameraPreset::Top, CameraPreset::Iso}) {
    if (name == to_string(p)) return p;
  }
  return std::nullopt;
}

const char* camera_preset_names() {
  return "front, side, top, iso";
}

Aabb scene_bounds(const Scene& scene) {
  Aabb box{Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1)};
  bool empty = true;
  for (const EllipsoidShape& e : scene.ellipsoids) {
    // Support of the ellipsoid along each world axis: sqrt(sum_j (R_ij r_j)^2).
    const Eigen::Matrix3d scaled = e.rotation * e.radii.asDiagonal();
    const Eigen::Vector3d half = scaled.rowwise().norm();
    grow(box, empty, e.center - half, e.center + half);
  }
  for (const TriangleMesh& m : scene.meshes) {
    for (const Eigen::Vector3d& v : m.vertices) grow(box, empty, v, v);
  }
  for (const ContactMarker& k : scene.markers) {
    const Eigen::Vector3d tip = k.point + k.length * k.normal.normalized();
    grow(box, empty, k.point.cwiseMin(tip), k.point.cwiseMax(tip));
  }
  for (const PlaneShape& p : scene.planes) {
    const Eigen::Vector3d n = p.normal.normalized();
    const Eigen::Vector3d c = p.near - (n.dot(p.near) - p.offset / p.normal.norm()) * n;
    grow(box, empty, c - Eigen::Vector3d::Constant(p.half_size),
         c + Eigen::Vector3d::Constant(p.half_size));
  }
  for (const LineSegment& l : scene.lines) grow(box, empty, l.a.cwiseMin(l.b), l.a.cwiseMax(l.b));
  return box;
}

Camera frame_scene(const Scene& scene, CameraPreset preset, double aspect) {
  switch (preset) {
    case CameraPreset::Front:
      return frame_scene_along(scene, {0, 0, 1}, {0, 1, 0}, aspect);
    case CameraPreset::Side:
      return frame_scene_along(scene, {1, 0, 0}, {0, 1, 0}, aspect);
    case CameraPreset::Top:
      return frame_scene_along(scene, {0, 1, 0}, {0, 0, -1}, aspect);
    case CameraPreset::Iso:
      break;
  }
  return frame_scene_along(scene, {1.0, 0.9, 1.3}, {0, 1, 0}, aspect);
}

Camera frame_scene_along(const Scene& scene, const Eigen::Vector3d& toward_eye,
                         const Eigen::Vector3d& up, double aspect) {
  const Aabb box = scene_bounds(scene);
  const Eigen::Vector3d center = (box.min + box.max) / 2;
  const Eigen::Vector3d direction = toward_eye.normalized();
  Camera camera{center, center, up, 30.0};
  // The distance along `direction` at which each corner of the box projects inside the view:
  // with the corner at offset (x, y, z) in the camera's (right, up, back) frame, |x| <= (d - z)
  // tan(half_fov_x) and likewise for y. The tightest d over the eight corners, times the margin.
  const double tan_y = std::tan(camera.fov_y_degrees * kPi / 360), tan_x = tan_y * aspect;
  const Eigen::Vector3d right = up.cross(direction).normalized();
  const Eigen::Vector3d true_up = direction.cross(right);
  const Eigen::Vector3d half = (box.max - box.min) / 2;
  double distance = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d offset((corner & 1 ? 1 : -1) * half.x(), (corner & 2 ? 1 : -1) * half.y(),
                                 (corner & 4 ? 1 : -1) * half.z());
    const double z = offset.dot(direction);
    distance = std::max(distance, z + std::abs(offset.dot(right)) / tan_x);
    distance = std::max(distance, z + std::abs(offset.dot(true_up)) / tan_y);
  }
  camera.eye = center + kFrameMargin * std::max(distance, 1e-9) * direction;
  return camera;
}

}  // namespace ovoid::render
