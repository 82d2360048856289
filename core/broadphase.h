// ovoid::SweepAndPrune — the pairs of axis-aligned boxes that overlap, kept incrementally.
//
// Broad phase of the frame loop (anim/check.h): given one box per ellipsoid (Ellipsoid::aabb(), in
// world coordinates), find every pair whose closed boxes intersect (touching boxes count, so that
// touching ellipsoids are never dropped). Sweep and prune (Baraff, "Dynamic simulation of
// non-penetrating rigid bodies", PhD thesis, Cornell 1992, §7.2; Cohen, Lin, Manocha & Ponamgi,
// I-COLLIDE, 1995) on one axis: the one along which the box centres spread most (a standing
// figure is tall and narrow, so its x axis prunes little). The boxes are kept sorted by their
// lower bound on that axis between calls and re-sorted by insertion sort, which costs O(n + swaps)
// when the order barely changes from one frame to the next (coherent motion); the sweep then
// tests the other two axes only for boxes whose intervals on the sweep axis overlap. The result is
// exactly brute_force_pairs's set (property-tested), in no particular order.
// bench/check_bench.cpp measures it beside the brute force on the shared clips (docs/anim.md has
// the figures). A dynamic box tree was not implemented: at the sizes of a scene (30–200
// ellipsoids) the sweep is already a small part of a frame's cost.
#pragma once

#include <vector>

#include "core/ellipsoid.h"

namespace ovoid {

/// A pair of box indices, a < b.
struct BoxPair {
  int a;
  int b;
  bool operator==(const BoxPair& o) const { return a == o.a && b == o.b; }
  bool operator<(const BoxPair& o) const { return a < o.a || (a == o.a && b < o.b); }
};

/// True when the closed boxes intersect.
inline bool boxes_overlap(const Aabb& p, const Aabb& q) {
  return p.min.x() <= q.max.x() && q.min.x() <= p.max.x() && p.min.y() <= q.max.y() &&
         q.min.y() <= p.max.y() && p.min.z() <= q.max.z() && q.min.z() <= p.max.z();
}

/// Every overlapping pair by testing all n(n-1)/2 of them, sorted by (a, b). The reference.
std::vector<BoxPair> brute_force_pairs(const std::vector<Aabb>& boxes);

class SweepAndPrune {
 public:
  /// The overlapping pairs of `boxes`, a < b in each, in no particular order. The number of boxes
  /// may change between calls (the kept order is then rebuilt).
  const std::vector<BoxPair>& update(const std::vector<Aabb>& boxes);
  /// The last update's pairs.
  const std::vector<BoxPair>& pairs() const { return pairs_; }

 private:
  std::vector<int> order_;
  std::vector<BoxPair> pairs_;
  int axis_ = -1;
};

}  // namespace ovoid
