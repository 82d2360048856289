// The peers the benchmarks compare ovoid with, behind a small interface so that their headers stay
// in this file pair: FCL 0.7's ellipsoid–ellipsoid collide (libfcl-dev) and libccd's GJK on
// polyhedra (libccd-dev). Linked into bench/ targets only, never into the library or `ovoid`.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/ellipsoid.h"

namespace ovoid::bench {

/// FCL's narrow-phase solvers: GST_LIBCCD (the default: libccd's MPR, tolerance 1e-6) and
/// GST_INDEP (FCL's own GJK/EPA).
enum class FclSolver { Libccd, Indep };

/// An FCL collision object (fcl::Ellipsoidd at the ellipsoid's pose), built once before timing.
/// The pose uses the rounded rotation Ellipsoid::rotation(): FCL works in double from the start.
class FclEllipsoid {
 public:
  explicit FclEllipsoid(const Ellipsoid& e);
  ~FclEllipsoid();
  FclEllipsoid(FclEllipsoid&&) noexcept;
  FclEllipsoid& operator=(FclEllipsoid&&) noexcept;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// fcl::collide on the two objects with a default request (one contact, no contact data) and the
/// given solver; true when FCL reports a collision.
bool fcl_collide(const FclEllipsoid& a, const FclEllipsoid& b, FclSolver solver);

/// Cap on libccd GJK iterations (ccd_t::max_iterations; libccd's default is unlimited). GJK on
/// polyhedra of at most 170 vertices terminates in a few dozen iterations; reaching the cap makes
/// libccd answer "separated", and the result reports it.
inline constexpr unsigned long kGjkMaxIterations = 1000;

struct GjkResult {
  bool intersect;  ///< libccd's ccdGJKIntersect answer
  int iterations;  ///< GJK iterations, counted as calls of the first polyhedron's support function
  bool capped;     ///< kGjkMaxIterations reached (the answer is then libccd's default, separated)
};

/// libccd's GJK intersection test of two convex polyhedra given by their vertices (world, any
/// order; the support function scans them all).
GjkResult gjk_intersect(const std::vector<Eigen::Vector3d>& a,
                        const std::vector<Eigen::Vector3d>& b);

}  // namespace ovoid::bench
