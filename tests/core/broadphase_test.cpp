// Sweep and prune returns exactly the brute-force set of overlapping boxes, frame after frame.
#include <algorithm>
#include <catch2/catch.hpp>
#include <iostream>
#include <random>

#include "core/broadphase.h"

namespace {

ovoid::Aabb box(const Eigen::Vector3d& center, const Eigen::Vector3d& half) {
  return {center - half, center + half};
}

}  // namespace

TEST_CASE("sweep and prune equals brute force on moving random boxes", "[core][broadphase]") {
  const unsigned seed = 20261214;
  std::cout << "broadphase_test seed " << seed << "\n";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(0.0, 10.0), size(0.1, 1.5), step(-0.3, 0.3);
  for (int n : {0, 1, 2, 7, 40, 150}) {
    std::vector<Eigen::Vector3d> centers(n), halves(n);
    for (int i = 0; i < n; ++i) {
      centers[i] = {position(rng), position(rng), position(rng)};
      halves[i] = {size(rng), size(rng), size(rng)};
    }
    ovoid::SweepAndPrune sweep;
    long overlapping = 0, total = 0;
    for (int frame = 0; frame < 50; ++frame) {
      std::vector<ovoid::Aabb> boxes;
      for (int i = 0; i < n; ++i) {
        centers[i] += Eigen::Vector3d(step(rng), step(rng), step(rng));
        boxes.push_back(box(centers[i], halves[i]));
      }
      // Exactly touching boxes count as overlapping: make a few touch on x.
      if (n >= 2 && frame % 5 == 0) {
        boxes[1].min.x() = boxes[0].max.x();
        boxes[1].min.y() = boxes[0].min.y();
        boxes[1].min.z() = boxes[0].min.z();
        boxes[1].max = boxes[1].max.cwiseMax(boxes[1].min);
      }
      const std::vector<ovoid::BoxPair> expected = ovoid::brute_force_pairs(boxes);
      CAPTURE(n, frame);
      std::vector<ovoid::BoxPair> found = sweep.update(boxes);
      std::sort(found.begin(), found.end());
      REQUIRE(found == expected);
      overlapping += static_cast<long>(expected.size());
      total += static_cast<long>(n) * (n - 1) / 2;
    }
    if (n >= 40) {
      // The sample is representative: some but not most pairs overlap.
      CAPTURE(n, overlapping, total);
      CHECK(overlapping > total / 100);
      CHECK(overlapping < total / 2);
    }
  }
}

TEST_CASE("sweep and prune follows a change in the number of boxes", "[core][broadphase]") {
  ovoid::SweepAndPrune sweep;
  std::vector<ovoid::Aabb> boxes = {box({0, 0, 0}, {1, 1, 1}), box({1.5, 0, 0}, {1, 1, 1})};
  REQUIRE(sweep.update(boxes).size() == 1);
  boxes.push_back(box({-1.5, 0, 0}, {1, 1, 1}));
  std::vector<ovoid::BoxPair> found = sweep.update(boxes);
  std::sort(found.begin(), found.end());
  REQUIRE(found == ovoid::brute_force_pairs(boxes));
  boxes.resize(1);
  REQUIRE(sweep.update(boxes).empty());
}
