// Writes a pair CSV (io/pairs_csv.h) for the `ovoid classify` throughput benchmark
// (bench/classify_throughput.sh). Usage: ovoid_make_pairs_csv separated|generic N OUT.csv
// - separated: N trivially separated pairs (random ellipsoids of the generic set's shape, the
//   second 20 units beyond the first along x: the enclosing spheres decide every pair);
// - generic: the generic set of testkit/pairsets.h (10,000 pairs, seed 51001 as in
//   bench/core_bench.cpp), repeated until N rows.
// Numbers are printed to round-trip exactly (format_pair_row: %.17g), as a tool writing pairs
// would.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include "io/pairs_csv.h"
#include "testkit/pairsets.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: ovoid_make_pairs_csv separated|generic N OUT.csv\n";
    return 2;
  }
  const std::string kind = argv[1];
  const long n = std::strtol(argv[2], nullptr, 10);
  std::ofstream out(argv[3], std::ios::binary);
  if (!out || n < 0 || (kind != "separated" && kind != "generic")) {
    std::cerr << "ovoid_make_pairs_csv: bad arguments or cannot write " << argv[3] << "\n";
    return 2;
  }
  out << ovoid::cli::pairs_csv_header() << '\n';
  if (kind == "separated") {
    std::mt19937 rng(15001);
    for (long i = 0; i < n; ++i) {
      const ovoid::Ellipsoid a = ovoid::testkit::random_ellipsoid(rng, 10.0);
      const ovoid::Ellipsoid b0 = ovoid::testkit::random_ellipsoid(rng, 10.0);
      const ovoid::Ellipsoid b(b0.center() + Eigen::Vector3d(20, 0, 0), b0.orientation(),
                               b0.radii());
      out << ovoid::cli::format_pair_row(a, b) << '\n';
    }
  } else {
    const ovoid::testkit::PairSet set = ovoid::testkit::generic_set(51001, 5000, 5000);
    for (long i = 0; i < n; ++i) {
      const ovoid::testkit::LabelledPair& p = set.pairs[static_cast<size_t>(i) % set.pairs.size()];
      out << ovoid::cli::format_pair_row(p.a, p.b) << '\n';
    }
  }
  return out ? 0 : 2;
}
