// The benchmark study's peer wrappers (bench/peers.h) on the thesis's approximating polyhedra
// (core/polyhedron.h, tested in tests/core), checked against the exact oracle.
#include <catch2/catch.hpp>

#include "bench/peers.h"
#include "core/polyhedron.h"
#include "testkit/pairsets.h"

using ovoid::Ellipsoid;

TEST_CASE("GJK on inscribed polyhedra and FCL agree with the oracle where it is clear", "[bench]") {
  // Premise: each polyhedron lies inside its ellipsoid, so polyhedra that intersect mean
  // ellipsoids that collide; and both peers are right on pairs far from tangency.
  const ovoid::testkit::PairSet set = ovoid::testkit::generic_set(7002, 100, 100);
  INFO("seed 7002");
  int polyhedra_collide = 0;
  for (const ovoid::testkit::LabelledPair& p : set.pairs) {
    for (int n : {6, 50, 170}) {
      const ovoid::bench::GjkResult g =
          ovoid::bench::gjk_intersect(ovoid::ellipsoid_polyhedron(p.a, ovoid::polyhedron_grid(n)).vertices,
                                      ovoid::ellipsoid_polyhedron(p.b, ovoid::polyhedron_grid(n)).vertices);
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
