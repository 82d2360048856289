#include "render/view.h"

#include <algorithm>
#include <cmath>

#include "core/constant.h"

namespace ovoid::render {

Eigen::Vector3d unit_or_z(const Eigen::Vector3d& v) {
  const double norm = v.norm();
  return norm > 0 && std::isfinite(norm) ? Eigen::Vector3d(v / norm) : Eigen::Vector3d::UnitZ();
}

// Frisvad's branchless construction as revised by Duff et al., "Building an orthonormal basis,
// revisited", JCGT 6(1) 2017: no division by a small number for any unit n.
Eigen::Matrix3d frame_along(const Eigen::Vector3d& n) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z()), b = n.x() * n.y() * a;
  Eigen::Matrix3d f;
  f.col(0) = Eigen::Vector3d(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
  f.col(1) = Eigen::Vector3d(b, sign + n.y() * n.y() * a, -n.y());
  f.col(2) = n;
  return f;
}

std::array<float, 16> to_gl(const Eigen::Matrix4d& m) {
  std::array<float, 16> out{};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out[4 * c + r] = static_cast<float>(m(r, c));
  }
  return out;
}

ViewSetup setup_view(const Camera& camera, const Aabb& bounds, double aspect) {
  const Eigen::Vector3d forward = unit_or_z(camera.target - camera.eye);
  Eigen::Vector3d right = forward.cross(camera.up);
  if (right.norm() < 1e-12) right = forward.cross(Eigen::Vector3d::UnitX());
  right.normalize();
  const Eigen::Vector3d up = right.cross(forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(camera.eye);
  view(1, 3) = -up.dot(camera.eye);
  view(2, 3) = forward.dot(camera.eye);

  // Near and far planes bracket the scene's bounding sphere along the view direction.
  const Eigen::Vector3d center = (bounds.min + bounds.max) / 2;
  const double radius = std::max((bounds.max - bounds.min).norm() / 2, 1e-9);
  const double depth = forward.dot(center - camera.eye);
  const double far_plane = std::max(depth + 1.5 * radius, 1e-6);
  const double near_plane = std::max(depth - 1.5 * radius, far_plane * 1e-4);
  const double f = 1.0 / std::tan(camera.fov_y_degrees * kPi / 360);
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  projection(2, 3) = 2 * far_plane * near_plane / (near_plane - far_plane);
  projection(3, 2) = -1;

  const Eigen::Vector3d light = (-forward + 0.6 * up - 0.4 * right).normalized();
  return {projection * view, view, camera.eye, light};
}

}  // namespace ovoid::render
