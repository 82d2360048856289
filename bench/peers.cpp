#include "bench/peers.h"

#include <ccd/ccd.h>

#include <fcl/geometry/shape/ellipsoid.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

namespace ovoid::bench {

struct FclEllipsoid::Impl {
  fcl::CollisionObjectd object;
};

namespace {

fcl::Transform3d pose(const Ellipsoid& e) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = e.rotation();
  t.translation() = e.center();
  return t;
}

}  // namespace

FclEllipsoid::FclEllipsoid(const Ellipsoid& e)
    : impl_(new Impl{fcl::CollisionObjectd(
          std::make_shared<fcl::Ellipsoidd>(e.radii()(0), e.radii()(1), e.radii()(2)), pose(e))}) {}
FclEllipsoid::~FclEllipsoid() = default;
FclEllipsoid::FclEllipsoid(FclEllipsoid&&) noexcept = default;
FclEllipsoid& FclEllipsoid::operator=(FclEllipsoid&&) noexcept = default;

bool fcl_collide(const FclEllipsoid& a, const FclEllipsoid& b, FclSolver solver) {
  fcl::CollisionRequestd request;
  request.gjk_solver_type = solver == FclSolver::Libccd ? fcl::GST_LIBCCD : fcl::GST_INDEP;
  fcl::CollisionResultd result;
  fcl::collide(&a.impl().object, &b.impl().object, request, result);
  return result.isCollision();
}

namespace {

struct CcdPolyhedron {
  const std::vector<Eigen::Vector3d>* vertices;
  int* support_calls;
};

void polyhedron_support(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const CcdPolyhedron& p = *static_cast<const CcdPolyhedron*>(obj);
  ++*p.support_calls;
  const Eigen::Vector3d d(dir->v[0], dir->v[1], dir->v[2]);
  const std::vector<Eigen::Vector3d>& v = *p.vertices;
  size_t best = 0;
  double best_dot = v[0].dot(d);
  for (size_t i = 1; i < v.size(); ++i) {
    const double dot = v[i].dot(d);
    if (dot > best_dot) {
      best_dot = dot;
      best = i;
    }
  }
  ccdVec3Set(out, v[best](0), v[best](1), v[best](2));
}

}  // namespace

GjkResult gjk_intersect(const std::vector<Eigen::Vector3d>& a,
                        const std::vector<Eigen::Vector3d>& b) {
  int calls_a = 0, calls_b = 0;
  const CcdPolyhedron pa{&a, &calls_a}, pb{&b, &calls_b};
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = polyhedron_support;
  ccd.support2 = polyhedron_support;
  ccd.max_iterations = kGjkMaxIterations;
  const bool intersect = ccdGJKIntersect(&pa, &pb, &ccd) != 0;
  // libccd's GJK calls each support function once before its loop and once per iteration.
  const int iterations = calls_a - 1;
  return {intersect, iterations, static_cast<unsigned long>(iterations) >= kGjkMaxIterations};
}

}  // namespace ovoid::bench
