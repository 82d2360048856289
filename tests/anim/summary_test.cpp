// The summary stage alone: frame intervals, the deepest frame, the tunnelling watch.
#include "anim/summary.h"

#include <catch2/catch.hpp>

namespace {

using namespace ovoid;
using namespace ovoid::anim;

Contact contact_with_scale(double s) {
  Contact c;
  c.scale = s;
  c.depth = 1 - s;
  c.point = {s, 0, 0};
  return c;
}

}  // namespace

TEST_CASE("a pair's frames become inclusive intervals and its deepest frame has the least s",
          "[anim][summary]") {
  PairSummaries summaries(9);
  const std::vector<std::pair<int, double>> frames{{1, 0.9}, {2, 0.8}, {3, 0.85},
                                                   {7, 0.5}, {8, 0.5}, {10, 0.95}};
  for (const auto& [k, s] : frames) summaries.add(5, 2, 0, k, contact_with_scale(s));
  summaries.add(3, 0, 1, 4, contact_with_scale(0.99));
  const std::vector<std::string> names{"b", "c", "a"};  // name order: 2, 0, 1
  const std::vector<PairSummary> out = summaries.sorted(NameOrder(names));
  REQUIRE(out.size() == 2);
  // ("a", "b") before ("b", "c"), whatever the order they were added in.
  CHECK((out[1].a == 0 && out[1].b == 1));
  const PairSummary& p = out[0];
  CHECK((p.a == 2 && p.b == 0));
  CHECK(p.intervals == std::vector<std::pair<int, int>>{{1, 3}, {7, 8}, {10, 10}});
  CHECK(p.frames == 6);
  CHECK(p.deepest_frame == 7);  // the first frame with the least s
  CHECK(p.min_scale == 0.5);
  CHECK(p.max_depth == 0.5);
  CHECK(p.point.x() == 0.5);
}

TEST_CASE("the tunnelling watch flags centres moving more than the smallest diameter",
          "[anim][summary]") {
  TunnelWatch watch(2);
  auto at = [](double x) {
    return std::vector<Ellipsoid>{Ellipsoid({x, 0, 0}, Eigen::Quaterniond::Identity(), {1, 0.5, 2}),
                                  Ellipsoid({0, 5, 0}, Eigen::Quaterniond::Identity(), {1, 1, 1})};
  };
  const std::vector<double> xs{0, 0.9, 1.8, 2.9, 3.0, 4.5};  // steps 0.9 0.9 1.1 0.1 1.5
  for (size_t k = 0; k < xs.size(); ++k) watch.observe(static_cast<int>(k), at(xs[k]));
  const std::vector<std::string> w = watch.warnings({"moving", "still"}, "cm");
  REQUIRE(w.size() == 1);
  CHECK_THAT(w[0], Catch::Matchers::Contains("moving moved more than its smallest diameter "
                                             "between 2 pairs of consecutive frames (first 2 to "
                                             "3, up to 1.5 cm)"));
}
