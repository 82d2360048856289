#include "render/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "render/text.h"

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

namespace {

void require_finite(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite())
    throw InputError(std::string("render scene: field '") + what + "' is not finite");
}

}  // namespace

void validate_scene(const Scene& scene) {
  for (const EllipsoidShape& e : scene.ellipsoids) {
    require_finite(e.center, "ellipsoids.center");
    require_finite(e.radii, "ellipsoids.radii");
    if (!(e.radii.minCoeff() > 0))
      throw InputError("render scene: field 'ellipsoids.radii' must be > 0");
  }
  for (const TriangleMesh& m : scene.meshes) {
    for (const Eigen::Vector3d& v : m.vertices) require_finite(v, "meshes.vertices");
    const int n = static_cast<int>(m.vertices.size());
    for (const Eigen::Vector3i& t : m.triangles) {
      if (t.minCoeff() < 0 || t.maxCoeff() >= n) {
        throw InputError("render scene: field 'meshes.triangles' indexes a vertex out of range");
      }
    }
  }
  for (const ContactMarker& k : scene.markers) {
    require_finite(k.point, "markers.point");
    require_finite(k.normal, "markers.normal");
  }
  for (const PlaneShape& p : scene.planes) {
    require_finite(p.normal, "planes.normal");
    require_finite(p.near, "planes.near");
    if (!(p.normal.norm() > 0))
      throw InputError("render scene: field 'planes.normal' must be non-zero");
  }
  for (const LineSegment& l : scene.lines) {
    require_finite(l.a, "lines.a");
    require_finite(l.b, "lines.b");
  }
}

// Swatches of side h/16 (at least 4 px) with a one-pixel dark outline, spaced by a third of
// their side, from the top left corner; those that do not fit are left out.
void paint_legend(Image& image, const std::vector<Color>& legend,
                  const std::vector<std::string>& legend_labels) {
  const int side = std::max(4, image.height / 16), gap = std::max(1, side / 3);
  const auto level = [](float c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
  };
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const int x0 = gap, y0 = gap + static_cast<int>(k) * (side + gap);
    if (x0 + side > image.width || y0 + side > image.height) break;
    const std::array<std::uint8_t, 3> fill = {level(legend[k].r), level(legend[k].g),
                                              level(legend[k].b)};
    for (int y = y0; y < y0 + side; ++y) {
      for (int x = x0; x < x0 + side; ++x) {
        const bool edge = x == x0 || y == y0 || x == x0 + side - 1 || y == y0 + side - 1;
        std::uint8_t* p = image.rgb.data() + (static_cast<std::size_t>(y) * image.width + x) * 3;
        for (int c = 0; c < 3; ++c) p[c] = edge ? 40 : fill[c];
      }
    }
    if (k < legend_labels.size() && !legend_labels[k].empty()) {
      LabelStyle style;
      style.pixel_height = std::max(8, side * 3 / 4);
      draw_label(image, x0 + side + gap, y0 + (side - style.pixel_height) / 2, legend_labels[k],
                 style);
    }
  }
}

void paint_labels(Image& image, const std::vector<TextLabel>& labels,
                  const Eigen::Matrix4d& view_projection) {
  if (labels.empty()) return;
  LabelStyle style;
  style.pixel_height = label_pixel_height(image.height);
  const int offset = std::max(3, style.pixel_height / 3);
  std::vector<TextBox> placed;  // anchored labels so far, to step past
  const auto overlaps = [](const TextBox& a, const TextBox& b) {
    return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height &&
           b.y < a.y + a.height;
  };
  for (const TextLabel& label : labels) {
    style.color = {
        static_cast<std::uint8_t>(std::lround(std::clamp(label.color.r, 0.f, 1.f) * 255)),
        static_cast<std::uint8_t>(std::lround(std::clamp(label.color.g, 0.f, 1.f) * 255)),
        static_cast<std::uint8_t>(std::lround(std::clamp(label.color.b, 0.f, 1.f) * 255))};
    if (!label.anchor) {
      draw_label(image, label.pixel.x(), label.pixel.y(), label.text, style);
      continue;
    }
    const Eigen::Vector4d clip = view_projection * label.anchor->homogeneous();
    if (!(clip.w() > 0)) continue;
    const double px = (clip.x() / clip.w() + 1) / 2 * image.width;
    const double py = (1 - clip.y() / clip.w()) / 2 * image.height;
    if (!std::isfinite(px) || !std::isfinite(py)) continue;
    // Right of and above the point, kept inside the image, then down past earlier labels.
    TextBox box = label_box(static_cast<int>(std::lround(px)) + offset,
                            static_cast<int>(std::lround(py)) - offset - style.pixel_height,
                            label.text, style);
    box.x = std::clamp(box.x, 0, std::max(0, image.width - box.width));
    box.y = std::clamp(box.y, 0, std::max(0, image.height - box.height));
    for (int tries = 0; tries < 64; ++tries) {
      const bool hit = std::any_of(placed.begin(), placed.end(),
                                   [&](const TextBox& p) { return overlaps(p, box); });
      if (!hit) break;
      box.y += box.height;
    }
    placed.push_back(box);
    draw_label(image, box.x + style.padding, box.y + style.padding, label.text, style);
  }
}

}  // namespace ovoid::render
