#include "anim/narrow.h"

namespace ovoid::anim {

Ellipsoid grown(const Ellipsoid& e, double delta) {
  return Ellipsoid(e.center(), e.orientation(), e.radii() * (1.0 + delta / e.min_radius()));
}

NarrowPhase::NarrowPhase(size_t pairs, double clearance)
    : index_(pairs, -1), half_clearance_(0.5 * clearance) {}

void NarrowPhase::prepare(size_t slot) {
  if (index_[slot] >= 0) return;
  index_[slot] = static_cast<int>(entries_.size());
  entries_.emplace_back();
}

const PairAnswer& NarrowPhase::answer(size_t slot, int k, int a, int b,
                                      const std::vector<Ellipsoid>& world,
                                      const std::vector<char>& changed, CheckStats& stats,
                                      const Contact* known) {
  prepare(slot);
  PairAnswer& entry = entries_[index_[slot]];
  if (entry.frame == k - 1 && !changed[a] && !changed[b]) {
    ++stats.reused;
    entry.frame = k;
    return entry;
  }
  ++stats.classified;
  const ClassifyResult answer = classify(world[a], world[b]);
  ++stats.decided_by[static_cast<int>(answer.decided_by)];
  entry.frame = k;
  entry.relation = answer.relation;
  entry.near = false;
  if (!entry.colliding() && half_clearance_ > 0) {
    entry.near = collides(
        classify(grown(world[a], half_clearance_), grown(world[b], half_clearance_)).relation);
  }
  if (entry.colliding() || entry.near) {
    entry.contact = known ? *known : contact(world[a], world[b]);
    ++stats.contacts;
    if (known) ++stats.contacts_known;
  }
  return entry;
}

}  // namespace ovoid::anim
