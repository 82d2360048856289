#include "anim/summary.h"

#include <algorithm>
#include <numeric>
#include <sstream>

namespace ovoid::anim {

void PairSummary::add(int k, const Contact& c) {
  if (!intervals.empty() && intervals.back().second == k - 1) {
    intervals.back().second = k;
  } else {
    intervals.push_back({k, k});
  }
  ++frames;
  if (deepest_frame < 0 || c.scale < min_scale) {
    deepest_frame = k;
    min_scale = c.scale;
    max_depth = c.depth;
    point = c.point;
    normal = c.normal;
  }
}

void PairSummary::add_skin(int k, double d, const Eigen::Vector3d& p) {
  if (!intervals.empty() && intervals.back().second == k - 1) {
    intervals.back().second = k;
  } else {
    intervals.push_back({k, k});
  }
  ++frames;
  skin = true;
  if (deepest_frame < 0 || d > max_depth) {
    deepest_frame = k;
    max_depth = d;
    point = p;
  }
}

PairSummary& PairSummaries::entry(size_t slot, int a, int b) {
  if (index_[slot] < 0) {
    index_[slot] = static_cast<int>(list_.size());
    list_.emplace_back();
    list_.back().a = a;
    list_.back().b = b;
  }
  return list_[index_[slot]];
}

void PairSummaries::add(size_t slot, int a, int b, int k, const Contact& c) {
  entry(slot, a, b).add(k, c);
}

void PairSummaries::add_skin(size_t slot, int a, int b, int k, double depth,
                             const Eigen::Vector3d& point) {
  entry(slot, a, b).add_skin(k, depth, point);
}

std::vector<PairSummary> PairSummaries::sorted(const NameOrder& order) const {
  std::vector<PairSummary> out = list_;
  std::sort(out.begin(), out.end(), [&](const PairSummary& x, const PairSummary& y) {
    return order.pair_less(x.a, x.b, y.a, y.b);
  });
  return out;
}

void TunnelWatch::observe(int k, const std::vector<Ellipsoid>& world) {
  for (size_t i = 0; i < world.size(); ++i) {
    const Ellipsoid& e = world[i];
    if (started_ && (watched_.empty() || watched_[i])) {
      const double moved = (e.center() - previous_[i]).norm();
      if (moved > 2.0 * e.min_radius()) {
        if (count_[i]++ == 0) first_[i] = k - 1;
        max_[i] = std::max(max_[i], moved);
      }
    }
    previous_[i] = e.center();
  }
  started_ = true;
}

std::vector<std::string> TunnelWatch::warnings(const std::vector<std::string>& names,
                                               const std::string& units) const {
  std::vector<int> order(names.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return names[i] < names[j]; });
  std::vector<std::string> out;
  for (int i : order) {
    if (count_[i] == 0) continue;
    std::ostringstream w;
    w << "possible tunnelling: " << names[i] << " moved more than its smallest diameter between "
      << count_[i] << " pairs of consecutive frames (first " << first_[i] << " to " << first_[i] + 1
      << ", up to " << max_[i] << " " << (units.empty() ? "file units" : units)
      << "); check at a higher --fps";
    out.push_back(w.str());
  }
  return out;
}

}  // namespace ovoid::anim
