// ovoid::classify — the certified separation test of two ellipsoids.
//
// classify(a, b) answers Separated, Touching or Overlapping for the exact ellipsoids defined in
// core/ellipsoid.h, and is never wrong: every sign it uses is either certified by a rigorous
// error bound or computed exactly. It tries, in order, and stops at the first level that decides:
//   1. pre-tests (core/prefilter.h): enclosing spheres disjoint → separated; core spheres
//      overlapping → overlapping; boxes disjoint → separated. A few nanoseconds.
//   2. the double filter: the rearranged quartic (core/characteristic.h) in Filtered<double>,
//      then the certified Sturm signs (core/roots.h). Decides all but pairs within about 1e-8
//      (relative) of tangency. Worst-case error bound: each sign is accepted only when |v| exceeds
//      its computed bound d·m (core/filtered.h); nothing is assumed about the input's conditioning.
//      A non-finite intermediate (overflow, NaN) leaves the sign uncertain and escalates.
//   3. the extended filter: the same in Filtered<long double> (64-bit significand), where the
//      hardware provides it; skipped where long double is no wider than double (valgrind, or an
//      x87 control word set to double precision: checked on every call).
//   4. exact: spheres by |c_A - c_B|² against (r_A + r_B)²; any other pair by the exact quartic
//      in dyadic integers and an exact Sturm count (core/exact.h). Always decides; the only level
//      that can answer Touching (tangency is an equality, which no floating-point filter certifies).
// The result says which level decided. Cost: ~10 ns for pre-tested pairs, ~50-100 ns through the
// double filter, ~0.3 µs extended, tens of µs exact (see the README's benchmark table).
#pragma once

#include <optional>
#include <string>

#include "core/ellipsoid.h"
#include "core/relation.h"

namespace ovoid {

/// Which level of classify decided the answer.
enum class Decider {
  SphereSeparation,  ///< enclosing spheres disjoint
  SphereOverlap,     ///< core spheres overlap
  BoxSeparation,     ///< axis-aligned boxes disjoint
  DoubleFilter,      ///< certified Sturm signs in filtered double
  ExtendedFilter,    ///< certified Sturm signs in filtered long double
  ExactSpheres,      ///< both spheres: exact distance comparison
  Exact,             ///< exact quartic and exact Sturm count
};
inline constexpr int kDeciderCount = 7;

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
std::optional<Relation> extended_filter_level(const Ellipsoid& a, const Ellipsoid& b);
Relation exact_level(const Ellipsoid& a, const Ellipsoid& b);

/// True when long double arithmetic really carries a 64-bit significand right now.
bool long_double_is_extended();

/// The methods `ovoid classify --method` offers.
enum class Method {
  Certified,            ///< classify()
  CofactorSturm,        ///< thesis: cofactor quartic, Sturm sequence, plain double
  CofactorDescartes,    ///< thesis: cofactor quartic, discriminant + Descartes, plain double
  RearrangedSturm,      ///< thesis: rearranged quartic, Sturm sequence, plain double
  RearrangedDescartes,  ///< thesis: rearranged quartic, discriminant + Descartes, plain double
  ContactFunction,      ///< Perram–Wertheim scale s: s > 1 separated, s = 1 touching, s < 1 overlap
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
