#include "core/broadphase.h"

#include <algorithm>
#include <numeric>

namespace ovoid {

std::vector<BoxPair> brute_force_pairs(const std::vector<Aabb>& boxes) {
  std::vector<BoxPair> pairs;
  const int n = static_cast<int>(boxes.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (boxes_overlap(boxes[a], boxes[b])) pairs.push_back({a, b});
    }
  }
  return pairs;
}

const std::vector<BoxPair>& SweepAndPrune::update(const std::vector<Aabb>& boxes) {
  const int n = static_cast<int>(boxes.size());
  if (static_cast<int>(order_.size()) != n) {
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0);
  }
  // Insertion sort on the lower x bound, starting from the previous frame's order.
  swaps_ = 0;
  for (int i = 1; i < n; ++i) {
    const int moving = order_[i];
    const double key = boxes[moving].min.x();
    int k = i - 1;
    while (k >= 0 && boxes[order_[k]].min.x() > key) {
      order_[k + 1] = order_[k];
      --k;
      ++swaps_;
    }
    order_[k + 1] = moving;
  }
  pairs_.clear();
  for (int i = 0; i < n; ++i) {
    const Aabb& p = boxes[order_[i]];
    for (int k = i + 1; k < n; ++k) {
      const Aabb& q = boxes[order_[k]];
      if (q.min.x() > p.max.x()) break;
      if (p.min.y() <= q.max.y() && q.min.y() <= p.max.y() && p.min.z() <= q.max.z() &&
          q.min.z() <= p.max.z()) {
        const int a = order_[i], b = order_[k];
        pairs_.push_back(a < b ? BoxPair{a, b} : BoxPair{b, a});
      }
    }
  }
  std::sort(pairs_.begin(), pairs_.end());
  return pairs_;
}

}  // namespace ovoid
