// The constants of ovoid, each defined once: π, the unit roundoff of double, and
// Constant<T>::of(k), the small integer k in scalar type T, exactly. The generic constructions of
// core/characteristic.h and core/roots.h run on double, the filtered and bounded types and Dyadic;
// each type that cannot be built from an int specialises Constant beside its definition.
#pragma once

namespace ovoid {

/// π, the double nearest to it (the literal has more digits than a double holds).
inline constexpr double kPi = 3.14159265358979323846;

/// The unit roundoff of double, u = 2^-53: with round to nearest, fl(x op y) = (x op y)(1 + δ),
/// |δ| <= u, for + - × / and √ without underflow (Higham, "Accuracy and Stability of Numerical
/// Algorithms", §2.2). Every error bound of core/ is written in units of it.
inline constexpr double kUnitRoundoff = 0x1p-53;

template <class T>
struct Constant {
  static T of(int k) { return T(k); }
};

}  // namespace ovoid
