#include "app/render_pair.h"

#include <algorithm>
#include <cmath>

#include "render/stock_scenes.h"

namespace ovoid::cli {
namespace {

/// The pair moved to its midpoint and scaled by a power of two so that its larger semi-axis is
/// about 1, when its sizes or centres are outside [2^-20, 2^20]: the contact function's normal
/// and the drawing's plane lose every digit at radii of 1e-300 ("field 'planes.normal' must be
/// non-zero", issue 17). The relation is decided on the pair as written; the picture of a pair
/// is the same under a common similarity (the camera frames it).
struct Normalised {
  Ellipsoid a, b;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double scale = 1;  ///< normalised = (written - origin) * scale
};

Normalised normalised(const Ellipsoid& a, const Ellipsoid& b) {
  const double size = std::max(a.radii().maxCoeff(), b.radii().maxCoeff());
  const double far = std::max(a.center().cwiseAbs().maxCoeff(), b.center().cwiseAbs().maxCoeff());
  constexpr double kLow = 0x1p-20, kHigh = 0x1p20;
  if (size >= kLow && size <= kHigh && far <= kHigh) return {a, b};
  const Eigen::Vector3d origin = 0.5 * a.center() + 0.5 * b.center();
  const double scale = std::ldexp(1.0, -std::ilogb(size));
  auto moved = [&](const Ellipsoid& e) {
    return Ellipsoid((e.center() - origin) * scale, e.orientation(), e.radii() * scale);
  };
  return {moved(a), moved(b), origin, scale};
}

}  // namespace

ClassifiedPair classified_pair(const Ellipsoid& a, const Ellipsoid& b, float opacity) {
  const Relation relation = classify(a, b).relation;
  const Normalised n = normalised(a, b);
  Contact c = contact(n.a, n.b);
  render::Scene scene = render::pair_scene(n.a, n.b, relation, c, opacity);
  // The contact as the pair is written (the scale s and the normal are unchanged by a similarity).
  c.point = n.origin + c.point / n.scale;
  c.depth /= n.scale;
  c.plane.offset = c.plane.offset / n.scale + c.plane.normal.dot(n.origin);
  return ClassifiedPair{std::move(scene), relation, c};
}

}  // namespace ovoid::cli
