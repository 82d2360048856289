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
  // The sweep axis: the largest spread of the box centres (sums of min + max, twice the centre).
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (const Aabb& b : boxes) {
    const Eigen::Vector3d c = b.min + b.max;
    sum += c;
    sum2 += c.cwiseProduct(c);
  }
  int axis = 0;
  if (n > 0) {
    const Eigen::Vector3d spread = sum2 - sum.cwiseProduct(sum) / n;
    spread.maxCoeff(&axis);
  }
  if (static_cast<int>(order_.size()) != n || axis != axis_) {
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0);
    axis_ = axis;
  }
  // Insertion sort on the lower bound, starting from the previous call's order.
  for (int i = 1; i < n; ++i) {
    const int moving = order_[i];
    const double key = boxes[moving].min(axis);
    int k = i - 1;
    while (k >= 0 && boxes[order_[k]].min(axis) > key) {
      order_[k + 1] = order_[k];
      --k;
    }
    order_[k + 1] = moving;
  }
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  pairs_.clear();
  for (int i = 0; i < n; ++i) {
    const Aabb& p = boxes[order_[i]];
    const double end = p.max(axis);
    for (int k = i + 1; k < n; ++k) {
      const Aabb& q = boxes[order_[k]];
      if (q.min(axis) > end) break;
      if (p.min(u) <= q.max(u) && q.min(u) <= p.max(u) && p.min(v) <= q.max(v) &&
          q.min(v) <= p.max(v)) {
        const int a = order_[i], b = order_[k];
        pairs_.push_back(a < b ? BoxPair{a, b} : BoxPair{b, a});
      }
    }
  }
  return pairs_;
}

}  // namespace ovoid
