// The exact oracle: the relation of two ellipsoids by the definition, in rational arithmetic.
//
// Independent of ovoid's certified path on purpose (it shares no code with core/): both
// ellipsoids are scaled by powers of two until every input is an integer (which changes neither
// the relation nor R = P(q)/|q|², the exact definition of core/ellipsoid.h); the quadrics A and B
// are built in world coordinates as integer matrices (positive multiples of the exact ones);
// f(λ) = det(λA + B) is expanded by the Leibniz formula over the 24 permutations; the distinct
// positive roots are counted by a Sturm sequence of positive multiples of the Euclidean
// remainders. GMP integers throughout; about a tenth of a millisecond a pair.
#pragma once

#include <string>

#include "core/ellipsoid.h"
#include "core/relation.h"

namespace ovoid::testkit {

Relation oracle_relation(const Ellipsoid& a, const Ellipsoid& b);

/// Number of distinct positive roots of det(λA + B), exactly (0, 1 or 2).
int oracle_positive_roots(const Ellipsoid& a, const Ellipsoid& b);

/// The compile time of the oracle (part of generator_stamp).
std::string oracle_stamp();

}  // namespace ovoid::testkit
