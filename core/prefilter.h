// Cheap pre-tests: enclosing spheres, core spheres and axis-aligned boxes.
//
// Certified versions (used by classify first): each answers true only when the conclusion holds
// for the exact ellipsoids, with the rounding of its few operations bounded; false means "cannot
// tell", never the opposite conclusion. Precondition: in_pretest_range(a, b) — the bounds are
// relative and do not cover underflow or overflow.
// Plain versions (thesis §5.3 and the benchmark's cheap alternatives): the relation the bounding
// or core volumes themselves have, in double, as an approximation of the ellipsoids' relation.
#pragma once

#include "core/ellipsoid.h"
#include "core/relation.h"

namespace ovoid {

/// The range where the certified pre-tests' error bounds hold: every semi-axis and centre
/// coordinate of both within [2^-128, 2^128] in magnitude (centre coordinates may be 0). Their
/// intermediates are of degree at most 4 in these lengths (the squared norm inside |S^T Δc|), so
/// none can leave the normal range. Outside it they may be wrong: a touching pair scaled by
/// 2^-270 was called separated by centre_line_separated and boxes_separated.
inline bool in_pretest_range(const Ellipsoid& a, const Ellipsoid& b) {
  constexpr double low = 0x1p-128, high = 0x1p128;
  auto in_range = [&](const Ellipsoid& e) {
    return e.min_radius() >= low && e.max_radius() <= high &&
           e.center().cwiseAbs().maxCoeff() <= high;
  };
  return in_range(a) && in_range(b);
}

/// The enclosing spheres (radius max_radius) are disjoint, so the ellipsoids are separated.
bool enclosing_spheres_separated(const Ellipsoid& a, const Ellipsoid& b);

/// The core spheres (radius min_radius) overlap, so the ellipsoids overlap.
bool core_spheres_overlap(const Ellipsoid& a, const Ellipsoid& b);

/// The tight axis-aligned boxes are disjoint, so the ellipsoids are separated.
bool boxes_separated(const Ellipsoid& a, const Ellipsoid& b);

/// The projections of the two ellipsoids on the line through their centres are disjoint, so they
/// are separated: |Δc|² > |S_A^T Δc| + |S_B^T Δc|, S = R D, Δc = c_B - c_A (a separating-axis
/// test on the centre line).
bool centre_line_separated(const Ellipsoid& a, const Ellipsoid& b);

/// The segment between the centres has a point inside both, so they overlap. With
/// α = |D_A^-1 R_A^T Δc| and β = |D_B^-1 R_B^T Δc| (each centre's distance from the other in the
/// other's unit metric), c_A + tΔc is inside A for t < 1/α and inside B for t > 1 - 1/β, so the
/// test is 1/α + 1/β > 1, i.e. α + β > αβ.
bool centre_segment_overlap(const Ellipsoid& a, const Ellipsoid& b);

/// Plain tests, in double, of the volumes that stand in for the ellipsoids (false positives and
/// negatives against the ellipsoids are the point of measuring them).
Relation enclosing_sphere_relation(const Ellipsoid& a, const Ellipsoid& b);
Relation core_sphere_relation(const Ellipsoid& a, const Ellipsoid& b);
Relation box_relation(const Ellipsoid& a, const Ellipsoid& b);

}  // namespace ovoid
