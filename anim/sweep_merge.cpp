// The continuous report: the sweep's meeting times merged with the sampled summaries (sweep.h).
#include <algorithm>
#include <limits>
#include <map>

#include "anim/summary.h"
#include "anim/sweep.h"

namespace ovoid::anim {
namespace {

using Times = std::vector<std::pair<double, double>>;

Times frame_times(const std::function<double(int)>& time_of, const PairSummary& p) {
  Times out;
  for (const auto& interval : p.intervals)
    out.push_back({time_of(interval.first), time_of(interval.second)});
  return out;
}

Times merged(Times list) {
  std::sort(list.begin(), list.end());
  Times out;
  for (const auto& t : list) {
    if (!out.empty() && t.first <= out.back().second) {
      out.back().second = std::max(out.back().second, t.second);
    } else {
      out.push_back(t);
    }
  }
  return out;
}

bool holds_frame(const std::function<double(int)>& time_of, const PairSummary* p, double t0,
                 double t1) {
  if (!p) return false;
  for (const auto& interval : p->intervals) {
    if (time_of(interval.first) <= t1 && time_of(interval.second) >= t0) return true;
  }
  return false;
}

/// One maximal meeting interval of a pair and its deepest instant found.
struct Episode {
  double t0 = 0, t1 = 0;
  double deepest_time = 0;
  Contact deepest{};
  bool deep = false;
  bool holds_contact_frame = false;
};

/// Sets the entry's times and its deepest instant from its episodes (a sampled deepest frame
/// stays unless an instant between frames is deeper).
void fill(PairSummary& p, const std::vector<const Episode*>& episodes,
          const std::function<double(int)>& time_of) {
  p.times.clear();
  const Episode* deepest = nullptr;
  for (const Episode* e : episodes) {
    p.times.push_back({e->t0, e->t1});
    if (!deepest || e->deepest.scale < deepest->deepest.scale) deepest = e;
  }
  if (p.deepest_frame >= 0) {
    p.deepest_time = time_of(p.deepest_frame);
    if (deepest && deepest->deepest.scale < p.min_scale) {
      p.deepest_time = deepest->deepest_time;
      p.min_scale = deepest->deepest.scale;
      p.max_depth = deepest->deepest.depth;
      p.point = deepest->deepest.point;
      p.normal = deepest->deepest.normal;
    }
  } else if (deepest) {
    p.deepest_time = deepest->deepest_time;
    p.min_scale = deepest->deepest.scale;
    p.max_depth = deepest->deepest.depth;
    p.point = deepest->deepest.point;
    p.normal = deepest->deepest.normal;
  }
}

}  // namespace

void sampled_times(const std::function<double(int)>& time_of, std::vector<PairSummary>& pairs) {
  for (PairSummary& p : pairs) {
    p.times = frame_times(time_of, p);
    p.deepest_time = p.deepest_frame >= 0 ? time_of(p.deepest_frame) : 0.0;
  }
}

std::vector<UndecidedPair> merge_sweep(SweepStage& sweep, const NameOrder& order, double tolerance,
                                       const std::function<double(int)>& time_of,
                                       std::vector<PairSummary>& collisions,
                                       std::vector<PairSummary>& contacts) {
  struct Entry {
    int a = -1, b = -1;  // by name
    PairSummary* collision = nullptr;
    PairSummary* contact = nullptr;
    const SweptPair* swept = nullptr;
  };
  std::map<std::pair<int, int>, Entry> pairs;
  auto entry = [&](int i, int j) -> Entry& {
    const std::pair<int, int> ab = order.ordered(i, j);
    Entry& e = pairs[{std::min(i, j), std::max(i, j)}];
    e.a = ab.first;
    e.b = ab.second;
    return e;
  };
  for (PairSummary& p : collisions) {
    if (p.skin) continue;
    entry(p.a, p.b).collision = &p;
  }
  for (PairSummary& p : contacts) {
    if (p.skin) continue;
    entry(p.a, p.b).contact = &p;
  }
  for (const SweptPair& s : sweep.pairs()) entry(s.a, s.b).swept = &s;

  std::vector<PairSummary> new_collisions, new_contacts;
  std::vector<UndecidedPair> undecided;
  for (auto& item : pairs) {
    Entry& e = item.second;
    Times all;
    if (e.swept) {
      // Undecided parts count as meeting in the times (conservative) and are listed too.
      all = e.swept->meeting;
      all.insert(all.end(), e.swept->undecided.begin(), e.swept->undecided.end());
    }
    for (const PairSummary* p : {e.collision, e.contact}) {
      if (!p) continue;
      const Times t = frame_times(time_of, *p);
      all.insert(all.end(), t.begin(), t.end());
    }
    std::vector<Episode> episodes;
    for (const auto& t : merged(all)) {
      Episode ep;
      ep.t0 = t.first;
      ep.t1 = t.second;
      ep.holds_contact_frame = holds_frame(time_of, e.contact, t.first, t.second);
      const bool sampled =
          ep.holds_contact_frame || holds_frame(time_of, e.collision, t.first, t.second);
      ep.deepest.scale = std::numeric_limits<double>::infinity();
      if (!sampled) {
        // Met only between frames: search its deepest instant (the sampled ones have theirs).
        const std::pair<double, Contact> d = sweep.deepest_in(e.a, e.b, t.first, t.second);
        ep.deepest_time = d.first;
        ep.deepest = d.second;
      }
      if (e.swept && e.swept->has_deepest && e.swept->deepest_time >= t.first &&
          e.swept->deepest_time <= t.second && e.swept->deepest.scale < ep.deepest.scale) {
        ep.deepest_time = e.swept->deepest_time;
        ep.deepest = e.swept->deepest;
      }
      ep.deep = holds_frame(time_of, e.collision, t.first, t.second) ||
                (ep.deepest.scale < 1 && ep.deepest.depth > tolerance);
      episodes.push_back(ep);
    }
    std::vector<const Episode*> deep, shallow;
    for (const Episode& ep : episodes) {
      if (ep.deep) deep.push_back(&ep);
      if (!ep.deep || ep.holds_contact_frame) shallow.push_back(&ep);
    }
    auto make = [&](PairSummary* base, const std::vector<const Episode*>& eps,
                    std::vector<PairSummary>& out) {
      if (eps.empty() && !base) return;
      PairSummary p;
      if (base) {
        p = *base;
      } else {
        p.a = e.a;
        p.b = e.b;
      }
      fill(p, eps, time_of);
      out.push_back(std::move(p));
    };
    make(e.collision, deep, new_collisions);
    make(e.contact, shallow, new_contacts);
    if (e.swept && !e.swept->undecided.empty()) undecided.push_back({e.a, e.b, e.swept->undecided});
  }
  for (const auto& lists :
       {std::make_pair(&collisions, &new_collisions), std::make_pair(&contacts, &new_contacts)}) {
    for (const PairSummary& p : *lists.first) {
      if (!p.skin) continue;
      lists.second->push_back(p);
      lists.second->back().times = frame_times(time_of, p);
      lists.second->back().deepest_time = time_of(p.deepest_frame);
    }
  }
  auto by_name = [&](const PairSummary& x, const PairSummary& y) {
    return order.pair_less(x.a, x.b, y.a, y.b);
  };
  collisions.swap(new_collisions);
  contacts.swap(new_contacts);
  std::sort(collisions.begin(), collisions.end(), by_name);
  std::sort(contacts.begin(), contacts.end(), by_name);
  std::sort(undecided.begin(), undecided.end(),
            [&](const UndecidedPair& x, const UndecidedPair& y) {
              return order.pair_less(x.a, x.b, y.a, y.b);
            });
  return undecided;
}

}  // namespace ovoid::anim
