// Constant<T>::of(k): the small integer k in scalar type T, exactly. The generic constructions of
// core/characteristic.h and core/roots.h run on double, the filtered and bounded types and Dyadic;
// each type that cannot be built from an int specialises this beside its definition.
#pragma once

namespace ovoid {

template <class T>
struct Constant {
  static T of(int k) { return T(k); }
};

}  // namespace ovoid
