// The unit shapes the renderer instances: a latitude–longitude unit sphere (for ellipsoids and
// marker balls), its wireframe lines, a unit arrow along +z (marker normals) and a unit square.
// All in the shape's own frame, normals unit, triangles counter-clockwise seen from outside.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ovoid::render {

struct ShapeMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<unsigned> indices;  ///< three per triangle
};

/// The unit sphere with `slices` meridians (>= 3) and `stacks` bands (>= 2); the seam vertices are
/// duplicated so normals are exact: (slices + 1)(stacks + 1) vertices, 2 · slices · (stacks - 1)
/// triangles.
ShapeMesh unit_sphere(int slices, int stacks);

/// Wireframe of the unit sphere: `latitudes` circles of latitude (equator included when odd) and
/// `meridians` half-circles, each drawn with `samples` segments per full turn. Pairs of endpoints.
std::vector<Eigen::Vector3f> unit_sphere_wire(int latitudes, int meridians, int samples);

/// An arrow from the origin to (0, 0, 1): a shaft of radius 0.035 up to z = 0.72 and a cone of
/// radius 0.09 to the tip, `sides` facets around.
ShapeMesh unit_arrow(int sides);

/// The square [-1, 1]² in the plane z = 0, normal +z.
ShapeMesh unit_square();

}  // namespace ovoid::render
