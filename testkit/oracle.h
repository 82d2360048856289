// The exact oracle: the relation of two ellipsoids by the definition, in rational arithmetic.
//
// Independent of ovoid's certified path on purpose (it shares no code with core/exact.cpp): the
// quadrics A and B are built in world coordinates with mpq_class from R = P(q)/|q|² (the exact
// definition of core/ellipsoid.h), f(λ) = det(λA + B) is expanded by the Leibniz formula over the
// 24 permutations, and the distinct positive roots are counted by a Sturm sequence of exact
// rational remainders (Euclidean division). Slow (about a millisecond a pair) and certain.
#pragma once

#include "core/ellipsoid.h"
#include "core/relation.h"

namespace ovoid::testkit {

Relation oracle_relation(const Ellipsoid& a, const Ellipsoid& b);

/// Number of distinct positive roots of det(λA + B), exactly (0, 1 or 2).
int oracle_positive_roots(const Ellipsoid& a, const Ellipsoid& b);

}  // namespace ovoid::testkit
