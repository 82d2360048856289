// The three-way answer of every separation test in ovoid.
#pragma once

namespace ovoid {

/// How two closed ellipsoids lie relative to each other (Wang, Wang & Kim, CAGD 18 (2001),
/// Theorem 1, on f(λ) = det(λA + B)):
/// - Separated: disjoint; f has two distinct positive roots.
/// - Touching: externally tangent, the interiors disjoint; f has a positive double root.
/// - Overlapping: the interiors meet (this includes containment and internal tangency).
enum class Relation { Separated, Touching, Overlapping };

/// "separated", "touching" or "overlapping".
const char* to_string(Relation relation);

/// True when the pair collides in ovoid's sense (overlapping or touching).
inline bool collides(Relation relation) {
  return relation != Relation::Separated;
}

}  // namespace ovoid
