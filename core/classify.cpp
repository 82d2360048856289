#include "core/classify.h"

#include <limits>

#include "core/characteristic.h"
#include "core/contact.h"
#include "core/exact.h"
#include "core/prefilter.h"
#include "core/roots.h"

namespace ovoid {

bool long_double_is_extended() {
  if (std::numeric_limits<long double>::digits < 64) return false;
  // volatile: evaluated at run time, under the current rounding precision.
  volatile long double one = 1.0L;
  volatile long double small = 0x1p-60L;
  volatile long double sum = one + small;
  return sum - one == small;
}

std::optional<Relation> prefilter_level(const Ellipsoid& a, const Ellipsoid& b) {
  if (enclosing_spheres_separated(a, b)) return Relation::Separated;
  if (core_spheres_overlap(a, b)) return Relation::Overlapping;
  if (boxes_separated(a, b)) return Relation::Separated;
  return std::nullopt;
}

std::optional<Relation> double_filter_level(const Ellipsoid& a, const Ellipsoid& b) {
  return certified_sturm(rearranged_from_frame(filtered_pair_frame(a, b)));
}

std::optional<Relation> extended_filter_level(const Ellipsoid& a, const Ellipsoid& b) {
  if (!long_double_is_extended()) return std::nullopt;
  return certified_sturm(rearranged_from_frame(extended_pair_frame(a, b)));
}

Relation exact_level(const Ellipsoid& a, const Ellipsoid& b) {
  if (a.is_sphere() && b.is_sphere()) return exact_sphere_relation(a, b);
  return exact_relation(a, b);
}

ClassifyResult classify(const Ellipsoid& a, const Ellipsoid& b) {
  if (enclosing_spheres_separated(a, b)) return {Relation::Separated, Decider::SphereSeparation};
  if (core_spheres_overlap(a, b)) return {Relation::Overlapping, Decider::SphereOverlap};
  if (boxes_separated(a, b)) return {Relation::Separated, Decider::BoxSeparation};
  if (std::optional<Relation> r = double_filter_level(a, b)) return {*r, Decider::DoubleFilter};
  if (a.is_sphere() && b.is_sphere()) return {exact_sphere_relation(a, b), Decider::ExactSpheres};
  if (std::optional<Relation> r = extended_filter_level(a, b)) return {*r, Decider::ExtendedFilter};
  return {exact_relation(a, b), Decider::Exact};
}

Relation classify_with(Method method, const Ellipsoid& a, const Ellipsoid& b) {
  switch (method) {
    case Method::Certified: return classify(a, b).relation;
    case Method::CofactorSturm: return sturm_relation(cofactor_quartic(a, b));
    case Method::CofactorDescartes: return descartes_relation(cofactor_quartic(a, b));
    case Method::RearrangedSturm: return sturm_relation(rearranged_quartic(a, b));
    case Method::RearrangedDescartes: return descartes_relation(rearranged_quartic(a, b));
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
    case Decider::SphereSeparation: return "sphere-separation";
    case Decider::SphereOverlap: return "sphere-overlap";
    case Decider::BoxSeparation: return "box-separation";
    case Decider::DoubleFilter: return "double-filter";
    case Decider::ExtendedFilter: return "extended-filter";
    case Decider::ExactSpheres: return "exact-spheres";
    case Decider::Exact: return "exact";
  }
  return "?";
}

namespace {
constexpr const char* kMethodNames[kMethodCount] = {
    "certified",        "cofactor-sturm",       "cofactor-descartes",
    "rearranged-sturm", "rearranged-descartes", "contact-function"};
}  // namespace

const char* to_string(Method method) { return kMethodNames[static_cast<int>(method)]; }

std::optional<Method> parse_method(const std::string& name) {
  for (int i = 0; i < kMethodCount; ++i) {
    if (name == kMethodNames[i]) return static_cast<Method>(i);
  }
  return std::nullopt;
}

}  // namespace ovoid
