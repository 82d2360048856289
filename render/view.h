// The camera's matrices and the small frames the renderer places shapes with.
//
// World coordinates in, OpenGL clip coordinates out: view = the rigid map to the eye's frame
// (x right, y up, looking down -z); projection = the usual symmetric perspective with near and far
// planes bracketing the scene's bounding sphere (1.5 radii either side of its centre's depth,
// near at least 1e-4 of far so depth precision stays usable).
#pragma once

#include <Eigen/Core>
#include <array>

#include "core/ellipsoid.h"
#include "render/scene.h"

namespace ovoid::render {

struct ViewSetup {
  Eigen::Matrix4d view_projection;
  Eigen::Matrix4d view;
  Eigen::Vector3d eye;
  Eigen::Vector3d light_direction;  ///< towards the headlight, world, unit
};

/// The matrices for the camera looking at a scene with the given bounds; aspect = width / height.
ViewSetup setup_view(const Camera& camera, const Aabb& bounds, double aspect);

/// v / |v|, or +z when v is zero or not finite.
Eigen::Vector3d unit_or_z(const Eigen::Vector3d& v);

/// A right-handed orthonormal frame whose third column is the unit vector n.
Eigen::Matrix3d frame_along(const Eigen::Vector3d& n);

/// Column-major float copy of a 4×4 matrix, as glUniformMatrix4fv reads it.
std::array<float, 16> to_gl(const Eigen::Matrix4d& m);

}  // namespace ovoid::render
