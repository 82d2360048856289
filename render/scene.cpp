#include "render/scene.h"

namespace ovoid::render {

Color state_color(ContactState state) {
  switch (state) {
    case ContactState::Free:
      return {0.45f, 0.6f, 0.8f};
    case ContactState::Touching:
      return {0.95f, 0.65f, 0.1f};
    case ContactState::Colliding:
      return {0.9f, 0.1f, 0.1f};
  }
  return {0.5f, 0.5f, 0.5f};
}

EllipsoidShape shape_of(const Ellipsoid& e, Color color, float opacity, bool wireframe) {
  return EllipsoidShape{e.center(), e.rotation(), e.radii(), color, opacity, wireframe};
}

Scene merged(Scene into, const Scene& from) {
  into.ellipsoids.insert(into.ellipsoids.end(), from.ellipsoids.begin(), from.ellipsoids.end());
  into.meshes.insert(into.meshes.end(), from.meshes.begin(), from.meshes.end());
  into.markers.insert(into.markers.end(), from.markers.begin(), from.markers.end());
  into.planes.insert(into.planes.end(), from.planes.begin(), from.planes.end());
  into.lines.insert(into.lines.end(), from.lines.begin(), from.lines.end());
  for (const Color& c : from.legend) {
    bool present = false;
    for (const Color& d : into.legend)
      present = present || (c.r == d.r && c.g == d.g && c.b == d.b);
    if (!present) into.legend.push_back(c);
  }
  return into;
}

}  // namespace ovoid::render
