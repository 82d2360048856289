#include "core/classify.h"

#include <algorithm>
#include <cmath>

#include "core/bounded.h"
#include "core/characteristic.h"
#include "core/contact.h"
#include "core/exact.h"
#include "core/prefilter.h"
#include "core/roots.h"

namespace ovoid {

std::optional<Relation> prefilter_level(const Ellipsoid& a, const Ellipsoid& b) {
  if (!in_pretest_range(a, b)) return std::nullopt;
  if (enclosing_spheres_separated(a, b)) return Relation::Separated;
  if (core_spheres_overlap(a, b)) return Relation::Overlapping;
  if (boxes_separated(a, b)) return Relation::Separated;
  if (centre_line_separated(a, b)) return Relation::Separated;
  if (centre_segment_overlap(a, b)) return Relation::Overlapping;
  return std::nullopt;
}

std::optional<Relation> double_filter_level(const Ellipsoid& a, const Ellipsoid& b) {
  const Quartic<Filtered<double>> f = filtered_quartic(a, b);
  // Descartes on the filtered coefficients first: all positive means no positive root.
  if (f.c[3].sign() > 0 && f.c[2].sign() > 0 && f.c[1].sign() > 0) return Relation::Overlapping;
  Quartic<Bounded<double>> p;
  for (int k = 0; k < 5; ++k) p.c[k] = Bounded<double>{f.c[k].v, f.c[k].bound()};
  return sturm_decide(normalized_roots(p)).relation;
}

std::optional<Relation> double_double_level(const Ellipsoid& a, const Ellipsoid& b) {
  using B = Bounded<DoubleDouble>;
  const PairFrame<B> frame =
      division_free_frame<B>(frame_inputs(a, b), [](double x) { return B::exact(x); });
  return sturm_decide(normalized_roots(rearranged_from_frame(frame))).relation;
}

Relation exact_level(const Ellipsoid& a, const Ellipsoid& b) {
  if (a.is_sphere() && b.is_sphere()) return exact_sphere_relation(a, b);
  return exact_relation(a, b);
}

namespace {

// A pair outside the pre-tests' range (in_pretest_range, core/prefilter.h) is scaled by a power
// of two — exact, and the relation does not change — so that it is inside; where no exact scaling
// brings it in (semi-axes 2^256 apart, or a centre 2^256 times the largest semi-axis, or a bit
// lost to underflow) it goes straight to the exact level.

/// `e` scaled by 2^k, or nullopt when a coordinate would lose a bit (underflow) or overflow.
std::optional<Ellipsoid> scaled_exactly(const Ellipsoid& e, int k) {
  Eigen::Vector3d c, r;
  for (int i = 0; i < 3; ++i) {
    c(i) = std::ldexp(e.center()(i), k);
    r(i) = std::ldexp(e.radii()(i), k);
    if (std::ldexp(c(i), -k) != e.center()(i) || std::ldexp(r(i), -k) != e.radii()(i) ||
        !std::isfinite(c(i)) || !std::isfinite(r(i))) {
      return std::nullopt;
    }
  }
  return Ellipsoid(c, e.orientation(), r);
}

ClassifyResult classify_out_of_range(const Ellipsoid& a, const Ellipsoid& b) {
  // Bring the larger of the two largest semi-axes into [0.5, 1).
  const int k = -(std::ilogb(std::max(a.max_radius(), b.max_radius())) + 1);
  const std::optional<Ellipsoid> sa = scaled_exactly(a, k), sb = scaled_exactly(b, k);
  if (sa && sb && in_pretest_range(*sa, *sb)) return classify(*sa, *sb);
  return {exact_level(a, b),
          a.is_sphere() && b.is_sphere() ? Decider::ExactSpheres : Decider::Exact};
}

}  // namespace

ClassifyResult classify(const Ellipsoid& a, const Ellipsoid& b) {
  if (!in_pretest_range(a, b)) return classify_out_of_range(a, b);
  if (enclosing_spheres_separated(a, b)) return {Relation::Separated, Decider::SphereSeparation};
  if (core_spheres_overlap(a, b)) return {Relation::Overlapping, Decider::SphereOverlap};
  if (boxes_separated(a, b)) return {Relation::Separated, Decider::BoxSeparation};
  if (centre_line_separated(a, b)) return {Relation::Separated, Decider::CentreLineSeparation};
  if (centre_segment_overlap(a, b)) return {Relation::Overlapping, Decider::CentreSegmentOverlap};
  if (std::optional<Relation> r = double_filter_level(a, b)) return {*r, Decider::DoubleFilter};
  if (a.is_sphere() && b.is_sphere()) return {exact_sphere_relation(a, b), Decider::ExactSpheres};
  if (std::optional<Relation> r = double_double_level(a, b))
    return {*r, Decider::DoubleDoubleFilter};
  return {exact_relation(a, b), Decider::Exact};
}

Relation classify_with(Method method, const Ellipsoid& a, const Ellipsoid& b) {
  switch (method) {
    case Method::Certified:
      return classify(a, b).relation;
    case Method::CofactorSturm:
      return sturm_relation(cofactor_quartic(a, b));
    case Method::CofactorDescartes:
      return descartes_relation(cofactor_quartic(a, b));
    case Method::RearrangedSturm:
      return sturm_relation(rearranged_quartic(a, b));
    case Method::RearrangedDescartes:
      return descartes_relation(rearranged_quartic(a, b));
    case Method::ContactFunction: {
      const double s = contact(a, b).scale;
      if (s > 1) return Relation::Separated;
      if (s == 1) return Relation::Touching;
      return Relation::Overlapping;
    }
  }
  return Relation::Overlapping;
}

const char* to_string(Decider decider) {
  switch (decider) {
    case Decider::SphereSeparation:
      return "sphere-separation";
    case Decider::SphereOverlap:
      return "sphere-overlap";
    case Decider::BoxSeparation:
      return "box-separation";
    case Decider::CentreLineSeparation:
      return "centre-line-separation";
    case Decider::CentreSegmentOverlap:
      return "centre-segment-overlap";
    case Decider::DoubleFilter:
      return "double-filter";
    case Decider::DoubleDoubleFilter:
      return "double-double-filter";
    case Decider::ExactSpheres:
      return "exact-spheres";
    case Decider::Exact:
      return "exact";
  }
  return "?";
}

namespace {
constexpr const char* kMethodNames[kMethodCount] = {
    "certified",        "cofactor-sturm",       "cofactor-descartes",
    "rearranged-sturm", "rearranged-descartes", "contact-function"};
}  // namespace

const char* to_string(Method method) {
  return kMethodNames[static_cast<int>(method)];
}

std::optional<Method> parse_method(const std::string& name) {
  for (int i = 0; i < kMethodCount; ++i) {
    if (name == kMethodNames[i]) return static_cast<Method>(i);
  }
  return std::nullopt;
}

}  // namespace ovoid
