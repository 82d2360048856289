#include "core/ellipsoid_columns.h"

#include <algorithm>

namespace ovoid {

EllipsoidColumns::EllipsoidColumns(const Ellipsoid* e, std::size_t n) : size_(n) {
  // Padded to a multiple of the widest vector with copies of the last ellipsoid, so that whole
  // vectors load past size() (their lanes' answers are never stored).
  padded_ = (n + kPadding - 1) / kPadding * kPadding;
  data_.resize(static_cast<std::size_t>(kFields) * padded_);
  for (std::size_t j = 0; j < padded_; ++j) {
    const Ellipsoid& x = e[std::min(j, n - 1)];
    double* d = data_.data() + j;
    auto put = [&](int field, double v) { d[static_cast<std::size_t>(field) * padded_] = v; };
    for (int i = 0; i < 3; ++i) {
      put(kCenter + i, x.center()(i));
      put(kRadii + i, x.radii()(i));
      put(kBoxHalf + i, x.box_half_extents()(i));
      put(kInverseRadii + i, x.inverse_radii()(i));
    }
    for (int k = 0; k < 9; ++k) {
      put(kScaledAxes + k, x.scaled_axes().data()[k]);
      put(kInverseScaledAxes + k, x.inverse_scaled_axes().data()[k]);
    }
    put(kOrientation + 0, x.orientation().w());
    put(kOrientation + 1, x.orientation().x());
    put(kOrientation + 2, x.orientation().y());
    put(kOrientation + 3, x.orientation().z());
    put(kAspect, x.max_radius() / x.min_radius());
  }
}

EllipsoidColumns::EllipsoidColumns(const std::vector<Ellipsoid>& e)
    : EllipsoidColumns(e.data(), e.size()) {}

Ellipsoid EllipsoidColumns::ellipsoid(std::size_t i) const {
  auto at = [&](int field) { return column(field)[i]; };
  return Ellipsoid(Eigen::Vector3d(at(kCenter), at(kCenter + 1), at(kCenter + 2)),
                   Eigen::Quaterniond(at(kOrientation), at(kOrientation + 1), at(kOrientation + 2),
                                      at(kOrientation + 3)),
                   Eigen::Vector3d(at(kRadii), at(kRadii + 1), at(kRadii + 2)));
}

}  // namespace ovoid
