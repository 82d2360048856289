// The labelled pair sets the core tests share, generated once per test process from fixed seeds
// (printed, so that a failure can be reproduced with the same data).
#pragma once

#include <iostream>

#include "testkit/pairsets.h"

namespace ovoid::test {

inline constexpr std::uint32_t kGenericSeed = 20011201;
inline constexpr std::uint32_t kNearTangentSeed = 20011202;
inline constexpr std::uint32_t kTouchingSeed = 20011203;
inline constexpr std::uint32_t kContainmentSeed = 20011204;
inline constexpr std::uint32_t kExtremeSeed = 20011205;

inline const testkit::PairSet& announce(const testkit::PairSet& set) {
  std::cout << "pair set '" << set.name << "': " << set.pairs.size() << " pairs, seed " << set.seed << '\n';
  return set;
}

/// The thesis-style generic set: 5,000 colliding and 5,000 separated pairs.
inline const testkit::PairSet& generic_pairs() {
  static const testkit::PairSet set = announce(testkit::generic_set(kGenericSeed, 5000, 5000));
  return set;
}
/// 40 random pairs per ε, each on both sides of tangency, ε = 1e-2 ... 1e-15.
inline const testkit::PairSet& near_tangent_pairs() {
  static const testkit::PairSet set = announce(testkit::near_tangent_set(kNearTangentSeed, 40));
  return set;
}
inline const testkit::PairSet& touching_pairs() {
  static const testkit::PairSet set = announce(testkit::touching_set(kTouchingSeed, 400));
  return set;
}
inline const testkit::PairSet& containment_pairs() {
  static const testkit::PairSet set = announce(testkit::containment_set(kContainmentSeed, 400));
  return set;
}
inline const testkit::PairSet& extreme_pairs() {
  static const testkit::PairSet set = announce(testkit::extreme_set(kExtremeSeed, 800));
  return set;
}

}  // namespace ovoid::test
