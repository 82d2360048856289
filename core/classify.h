// ovoid::classify — the certified separation test of two ellipsoids.
//
// classify(a, b) answers Separated, Touching or Overlapping for the exact ellipsoids defined in
// core/ellipsoid.h, and is never wrong: every sign it uses is either certified by a rigorous
// error bound or computed exactly. It tries, in order, and stops at the first level that decides:
//   1. pre-tests (core/prefilter.h): enclosing spheres disjoint → separated; core spheres
//      overlapping → overlapping; boxes disjoint → separated; projections on the centre line
//      disjoint → separated; a point of the centre segment inside both → overlapping. Each has
//      its rounding bounded; a few to twenty nanoseconds.
//   2. the double filter: the rearranged quartic (core/characteristic.h) with semi-static error
//      bounds (core/filtered.h), then the closed-form Sturm signs (core/roots.h) with running
//      error bounds (core/bounded.h). Each sign is accepted only when |v| exceeds its rigorous
//      bound; nothing is assumed about the input's conditioning. A non-finite intermediate
//      (overflow, NaN) leaves the sign unknown and escalates.
//   3. both spheres: |c_A - c_B|² against (r_A + r_B)², exactly (the quartic of two spheres has an
//      exact negative double root, and often a positive one when they touch).
//   4. the double-double filter: the division-free quartic (no rounding in the frame at all but
//      that of ~106-bit arithmetic) and the same Sturm signs in Bounded<DoubleDouble>.
//   5. exact: the division-free quartic in dyadic integers and exact Sturm signs (core/exact.h).
//      Always decides; with level 3 the only ones that can answer Touching (tangency is an
//      equality, which no floating-point filter certifies).
// The result says which level decided; the README's benchmark table gives each level's cost.
#pragma once

#include <optional>
#include <string>

#include "core/ellipsoid.h"
#include "core/relation.h"

namespace ovoid {

/// Which level of classify decided the answer.
enum class Decider {
  SphereSeparation,      ///< enclosing spheres disjoint
  SphereOverlap,         ///< core spheres overlap
  BoxSeparation,         ///< axis-aligned boxes disjoint
  CentreLineSeparation,  ///< projections on the centre line disjoint
  CentreSegmentOverlap,  ///< a point of the centre segment inside both
  DoubleFilter,          ///< certified Sturm signs in double
  ExactSpheres,          ///< both spheres: exact distance comparison
  DoubleDoubleFilter,    ///< certified Sturm signs in double-double
  Exact,                 ///< exact quartic and exact Sturm signs
};
inline constexpr int kDeciderCount = 9;

struct ClassifyResult {
  Relation relation;
  Decider decided_by;
};

/// The certified test. a and b may be given in either order: the answer is symmetric.
ClassifyResult classify(const Ellipsoid& a, const Ellipsoid& b);

/// The levels of classify one by one (for tests and benchmarks): each returns the relation when
/// it can certify it, nullopt otherwise. exact_level always decides.
std::optional<Relation> prefilter_level(const Ellipsoid& a, const Ellipsoid& b);
std::optional<Relation> double_filter_level(const Ellipsoid& a, const Ellipsoid& b);
std::optional<Relation> double_double_level(const Ellipsoid& a, const Ellipsoid& b);
Relation exact_level(const Ellipsoid& a, const Ellipsoid& b);

/// The methods `ovoid classify --method` offers.
enum class Method {
  Certified,            ///< classify()
  CofactorSturm,        ///< thesis: cofactor quartic, Sturm sequence, plain double
  CofactorDescartes,    ///< thesis: cofactor quartic, discriminant + Descartes, plain double
  RearrangedSturm,      ///< thesis: rearranged quartic, Sturm sequence, plain double
  RearrangedDescartes,  ///< thesis: rearranged quartic, discriminant + Descartes, plain double
  ContactFunction,  ///< Perram–Wertheim scale s: s > 1 separated, s = 1 touching, s < 1 overlap
};
inline constexpr int kMethodCount = 6;

/// The relation by one method. Only Method::Certified is certified; the thesis variants and the
/// contact function are plain floating point and can be wrong near tangency.
Relation classify_with(Method method, const Ellipsoid& a, const Ellipsoid& b);

const char* to_string(Decider decider);
/// "certified", "cofactor-sturm", "cofactor-descartes", "rearranged-sturm",
/// "rearranged-descartes", "contact-function".
const char* to_string(Method method);
std::optional<Method> parse_method(const std::string& name);

}  // namespace ovoid
