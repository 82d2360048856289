// The labelled pair sets the core tests share, generated from fixed seeds (printed, so that a
// failure can be reproduced with the same data) and labelled by the exact oracle.
#pragma once

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "testkit/pairsets.h"

namespace ovoid::test {

inline constexpr std::uint32_t kGenericSeed = 20011201;
inline constexpr std::uint32_t kNearTangentSeed = 20011202;
inline constexpr std::uint32_t kTouchingSeed = 20011203;
inline constexpr std::uint32_t kContainmentSeed = 20011204;
inline constexpr std::uint32_t kExtremeSeed = 20011205;

// CTest runs every test case in a process of its own; the oracle-labelled sets are generated
// once per build and cached as text under the build tree (keyed by the generator's build stamp).
template <class Generate>
testkit::PairSet cached(const std::string& key, Generate generate) {
  namespace fs = std::filesystem;
  std::string stamp = testkit::generator_stamp();
  for (char& c : stamp) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  const fs::path dir = fs::path(OVOID_TEST_CACHE) / "pairsets";
  const fs::path file = dir / (key + "-" + stamp + ".txt");
  testkit::PairSet set;
  if (std::ifstream in{file}) {
    std::stringstream text;
    text << in.rdbuf();
    set = testkit::deserialize(text.str());
  } else {
    set = generate();
    fs::create_directories(dir);
    const fs::path temp = file.string() + "." + std::to_string(::getpid());
    std::ofstream(temp) << testkit::serialize(set);
    fs::rename(temp, file);  // atomic: concurrent test processes never read a partial file
  }
  std::cout << "pair set '" << set.name << "': " << set.pairs.size() << " pairs, seed " << set.seed
            << '\n';
  return set;
}

/// The thesis-style generic set: 5,000 colliding and 5,000 separated pairs.
inline const testkit::PairSet& generic_pairs() {
  static const testkit::PairSet set =
      cached("generic", [] { return testkit::generic_set(kGenericSeed, 5000, 5000); });
  return set;
}
/// 40 random pairs per ε, each on both sides of tangency, ε = 1e-2 ... 1e-15.
inline const testkit::PairSet& near_tangent_pairs() {
  static const testkit::PairSet set =
      cached("near-tangent", [] { return testkit::near_tangent_set(kNearTangentSeed, 40); });
  return set;
}
inline const testkit::PairSet& touching_pairs() {
  static const testkit::PairSet set =
      cached("touching", [] { return testkit::touching_set(kTouchingSeed, 400); });
  return set;
}
inline const testkit::PairSet& containment_pairs() {
  static const testkit::PairSet set =
      cached("containment", [] { return testkit::containment_set(kContainmentSeed, 400); });
  return set;
}
inline const testkit::PairSet& extreme_pairs() {
  static const testkit::PairSet set =
      cached("extreme", [] { return testkit::extreme_set(kExtremeSeed, 800); });
  return set;
}

inline constexpr std::uint32_t kStressSeed = 20011206;
/// The numerical stress set (six kinds, pair i of kind i % 6).
inline const testkit::PairSet& stress_pairs() {
  static const testkit::PairSet set =
      cached("stress", [] { return testkit::stress_set(kStressSeed, 600); });
  return set;
}

}  // namespace ovoid::test
