// Writes demo_pairs.csv and demo_pairs.expected (labels by the exact oracle) into the folder given.
// Usage: make_demo_pairs assets/pairs
// The pairs are chosen to show where plain floating point fails and the certified test does not:
// near-tangent pairs either side of contact, exact tangency, nesting, thin shapes, far offsets.
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>

#include "core/contact.h"
#include "io/pairs_csv.h"
#include "testkit/oracle.h"
#include "testkit/pairsets.h"

using ovoid::Ellipsoid;

namespace {

Ellipsoid make(Eigen::Vector3d c, Eigen::Quaterniond q, Eigen::Vector3d r) {
  return Ellipsoid(c, q, r);
}

// Both ellipsoids scaled about their centres to s*(1 - eps): eps > 0 separated, < 0 overlapping.
std::pair<Ellipsoid, Ellipsoid> near(const Ellipsoid& a, const Ellipsoid& b, double eps) {
  const double t = ovoid::contact(a, b).scale * (1 - eps);
  return {make(a.center(), a.orientation(), a.radii() * t),
          make(b.center(), b.orientation(), b.radii() * t)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_demo_pairs DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  std::vector<std::pair<Ellipsoid, Ellipsoid>> pairs;
  const Eigen::Quaterniond id(1, 0, 0, 0);
  const Eigen::Quaterniond tilt = ovoid::testkit::euler_quaternion(0.3, -0.7, 1.1);
  const Eigen::Quaterniond turn = ovoid::testkit::euler_quaternion(2.0, 0.4, -0.2);
  const Ellipsoid a = make({0, 0, 0}, tilt, {3, 1, 0.5});
  const Ellipsoid b = make({2.5, 1.5, 0.2}, turn, {1, 2, 0.75});
  pairs.push_back({a, make({6, 2, 1}, turn, {1, 2, 0.75})});  // clearly separated
  pairs.push_back({a, b});                                    // generic
  pairs.push_back(
      {make({0, 0, 0}, id, {2, 2, 2}), make({3, 4, 0}, tilt, {3, 3, 3})});  // spheres touching
  pairs.push_back(
      {make({1, 2, 3}, Eigen::Quaterniond(1, 2, 3, 4), {15, 7.5, 45}),  // touching along axis 0
       make(Eigen::Vector3d(1, 2, 3) + Eigen::Vector3d(-20, 20, 10) * 0.75,
            Eigen::Quaterniond(1, 2, 3, 4), {7.5, 30, 15})});
  for (double eps : {1e-9, -1e-9, 1e-12, -1e-12, 1e-14, -1e-14}) pairs.push_back(near(a, b, eps));
  pairs.push_back(
      {make({0, 0, 0}, tilt, {4, 3, 2}), make({0.3, -0.2, 0.1}, turn, {1, 0.5, 0.25})});  // nested
  pairs.push_back(
      {make({0, 0, 0}, id, {4, 2, 1}), make({3, 0, 0}, id, {1, 0.5, 0.25})});  // internal tangency
  pairs.push_back(near(make({0, 0, 0}, tilt, {1, 1e-5, 1e-5}),
                       make({0.3, 0.2, -0.1}, turn, {1, 1, 1e-5}), 1e-10));
  pairs.push_back(near(make({1e6, -1e6, 1e6}, tilt, {3, 1, 0.5}),
                       make({1e6 + 2.5, -1e6 + 1.5, 1e6 + 0.2}, turn, {1, 2, 0.75}), -1e-10));
  pairs.push_back(
      {make({0, 0, 0}, id, {1, 1, 1}), make({2 + 0x1p-51, 0, 0}, id, {1, 1, 1})});  // 1 ulp apart
  pairs.push_back(
      {make({0, 0, 0}, id, {1, 1, 1}), make({2 - 0x1p-51, 0, 0}, id, {1, 1, 1})});  // 1 ulp into

  std::ofstream csv(dir + "/demo_pairs.csv"), expected(dir + "/demo_pairs.expected");
  csv << "# Made by assets/pairs/make_demo_pairs.cpp; labels in demo_pairs.expected by the exact "
         "oracle.\n";
  csv << ovoid::cli::pairs_csv_header() << '\n';
  for (const auto& [p, q] : pairs) {
    csv << ovoid::cli::format_pair_row(p, q) << '\n';
    expected << ovoid::to_string(ovoid::testkit::oracle_relation(p, q)) << '\n';
  }
  std::cerr << "wrote " << pairs.size() << " pairs to " << dir << '\n';
  return 0;
}
