// The benchmark study's geometry helpers: the thesis's approximating polyhedra (bench/polyhedron.h)
// and the peers' wrappers (bench/peers.h), checked against analytic cases and the exact oracle.
#include <catch2/catch.hpp>

#include "bench/peers.h"
#include "bench/polyhedron.h"
#include "testkit/pairsets.h"

using ovoid::Ellipsoid;
using ovoid::bench::approximating_polyhedron;
using ovoid::bench::thesis_grid;

TEST_CASE("the thesis polyhedra have 6, 50 and 170 vertices, all on the ellipsoid's surface",
          "[bench]") {
  std::mt19937 rng(7001);
  INFO("seed 7001");
  for (int n : {6, 50, 170}) {
    CAPTURE(n);
    for (int k = 0; k < 20; ++k) {
      const Ellipsoid e = ovoid::testkit::random_ellipsoid(rng, 10.0);
      const std::vector<Eigen::Vector3d> v = approximating_polyhedron(e, thesis_grid(n));
      REQUIRE(static_cast<int>(v.size()) == n);
      for (const Eigen::Vector3d& p : v) CHECK(e.level(p) == Approx(1.0).epsilon(1e-12));
      // Symmetric about the centre: the grid holds -p for every p (poles, and u shifted by π).
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d& p : v) sum += p - e.center();
      CHECK(sum.norm() < 1e-12 * n * e.max_radius());
    }
  }
  CHECK_THROWS(thesis_grid(7));
}

TEST_CASE("the octahedron of a sphere is the six axis points", "[bench]") {
  const Ellipsoid s(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(1, 0, 0, 0),
                    Eigen::Vector3d(2, 2, 2));
  const std::vector<Eigen::Vector3d> v = approximating_polyhedron(s, thesis_grid(6));
  for (const Eigen::Vector3d& p : v) {
    const Eigen::Vector3d d = (p - s.center()).cwiseAbs();
    CHECK(d.maxCoeff() == Approx(2.0));
    CHECK(d.sum() == Approx(2.0));
  }
}

TEST_CASE("GJK on inscribed polyhedra and FCL agree with the oracle where it is clear", "[bench]") {
  // Premise: each polyhedron lies inside its ellipsoid, so polyhedra that intersect mean
  // ellipsoids that collide; and both peers are right on pairs far from tangency.
  const ovoid::testkit::PairSet set = ovoid::testkit::generic_set(7002, 100, 100);
  INFO("seed 7002");
  int polyhedra_collide = 0;
  for (const ovoid::testkit::LabelledPair& p : set.pairs) {
    for (int n : {6, 50, 170}) {
      const ovoid::bench::GjkResult g =
          ovoid::bench::gjk_intersect(approximating_polyhedron(p.a, thesis_grid(n)),
                                      approximating_polyhedron(p.b, thesis_grid(n)));
      CHECK_FALSE(g.capped);
      CHECK(g.iterations >= 0);
      if (g.intersect) CHECK(ovoid::collides(p.truth));
      polyhedra_collide += g.intersect;
    }
  }
  CHECK(polyhedra_collide > 100);  // the sample exercises the intersecting branch

  const Ellipsoid a(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1, 0, 0, 0),
                    Eigen::Vector3d(1, 2, 3));
  const Ellipsoid near(Eigen::Vector3d(1.5, 0, 0), Eigen::Quaterniond(0, 0, 0, 1),
                       Eigen::Vector3d(1, 1, 1));
  const Ellipsoid far(Eigen::Vector3d(2.5, 0, 0), Eigen::Quaterniond(0, 0, 0, 1),
                      Eigen::Vector3d(1, 1, 1));
  for (ovoid::bench::FclSolver solver :
       {ovoid::bench::FclSolver::Libccd, ovoid::bench::FclSolver::Indep}) {
    const ovoid::bench::FclEllipsoid fa(a), fn(near), ff(far);
    CHECK(ovoid::bench::fcl_collide(fa, fn, solver));
    CHECK_FALSE(ovoid::bench::fcl_collide(fa, ff, solver));
  }
}
