// The one generator of labelled ellipsoid pairs, shared by tests, benchmarks and fuzzing.
//
// Every set is reproducible from its seed (std::mt19937) and labelled by the exact oracle
// (testkit/oracle.h), never by the code under test. The sets:
// - generic: the thesis's (§5.1.1): semi-axes uniform in [0.5, 3], three uniform Euler angles,
//   centres uniform in a cube of side kGenericCubeSide (sized so that about half the random pairs
//   collide), kept until the requested numbers of colliding and separated pairs are reached.
// - near_tangent: a random pair, both ellipsoids scaled about their centres by s*(1 - ε) (the
//   separated side) and by s*(1 + ε) (the overlapping side), s* the Perram–Wertheim touching
//   scale; the oracle decides the label (for the smallest ε the double s* itself is uncertain).
// - touching: exactly touching pairs constructible in doubles: spheres at Pythagorean-quadruple
//   distances, and equally oriented ellipsoids (integer quaternions) offset along a principal axis
//   by exactly the sum of their semi-axes there.
// - containment: one ellipsoid strictly inside the other, and internal tangency (B the image of A
//   under a homothety about a point of A's surface) — overlapping, by the definition.
// - extreme: needles and pancakes (aspect ratios to 1e5), pairs 1e6 from the origin, semi-axes
//   1e-6 and 1e6, each generic and near tangent.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/ellipsoid.h"
#include "core/relation.h"

namespace ovoid::testkit {

struct LabelledPair {
  Ellipsoid a;
  Ellipsoid b;
  Relation truth;  ///< by the exact oracle
  /// near_tangent: +ε for the pair built on the separated side, -ε on the overlapping side;
  /// 0 for the other sets.
  double epsilon;
};

struct PairSet {
  std::string name;
  std::uint32_t seed;
  std::vector<LabelledPair> pairs;
};

/// Side of the cube the generic set's centres are drawn from (file units).
inline constexpr double kGenericCubeSide = 4.5;

/// The ε list of the near-tangent set.
std::vector<double> near_tangent_epsilons();

/// A random ellipsoid as in the thesis: semi-axes uniform in [rmin, rmax], Euler angles uniform,
/// centre uniform in [0, side]^3.
Ellipsoid random_ellipsoid(std::mt19937& rng, double side, double rmin = 0.5, double rmax = 3.0);

/// The quaternion of three Euler angles (z, y, x order), as doubles (not exactly unit).
Eigen::Quaterniond euler_quaternion(double z, double y, double x);

PairSet generic_set(std::uint32_t seed, int colliding, int separated);
PairSet near_tangent_set(std::uint32_t seed, int pairs_per_epsilon,
                         const std::vector<double>& epsilons = near_tangent_epsilons());
PairSet touching_set(std::uint32_t seed, int count);
PairSet containment_set(std::uint32_t seed, int count);
PairSet extreme_set(std::uint32_t seed, int count);
/// The numerical stress set (issue 7): count pairs in six kinds, each on both sides of contact:
/// needle against pancake at aspect ratio 1e6 (ε = 1e-9), a pair 1e8 from the origin (ε = 1e-9),
/// a 1e-8 ellipsoid at the surface of a 1e8 one, generic pairs at ε = 1e-15, congruent equally
/// oriented ellipsoids offset to (1 ± 1e-12) of their touching distance (radii equal or 1e-12
/// apart: the quartic then has a double root), and internal tangency at aspect ratio 1e3.
PairSet stress_set(std::uint32_t seed, int count);
/// The name of kind k (0..5) of the stress set; pair i of stress_set is of kind i % 6.
const char* stress_kind(int k);

/// Fraction of pairs in a set whose truth is `relation` (for the representativeness checks).
double share(const PairSet& set, Relation relation);

/// A set as text (every double in hexadecimal floating point, so it reads back exactly) and back;
/// used to cache generated, oracle-labelled sets between test processes.
std::string serialize(const PairSet& set);
PairSet deserialize(const std::string& text);

/// Identifies the build of the generator and the oracle (their compile time): a cache made by
/// another build is never reused.
std::string generator_stamp();

}  // namespace ovoid::testkit
