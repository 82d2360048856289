// Bounding ellipsoids (core/fit.h, core/mvee.h, core/hull.h, core/enclose.h): the MVEE against
// analytic answers, exact enclosure of every vertex by every method, the MVEE as a lower bound,
// invariance under rigid motion, and the rejection of flat or malformed input.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <random>

#include "assets/meshes/head_mesh.h"
#include "core/enclose.h"
#include "core/error.h"
#include "core/fit.h"
#include "core/fit_input.h"
#include "core/hull.h"
#include "core/mvee.h"
#include "core/tolerances.h"
#include "tests/support/exact_enclosure.h"

namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using Points = std::vector<Eigen::Vector3d>;

constexpr std::uint32_t kSeed = 20260414;

Eigen::Quaterniond random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
}

Eigen::Vector3d sorted_descending(Eigen::Vector3d v) {
  std::sort(v.data(), v.data() + 3, [](double a, double b) { return a > b; });
  return v;
}

// Points on the surface of (c, q, r): uniform directions on the unit sphere, mapped by R D.
Points sample_surface(std::mt19937& rng, const Eigen::Vector3d& c, const Eigen::Quaterniond& q,
                      const Eigen::Vector3d& r, int count) {
  std::normal_distribution<double> g(0, 1);
  Points points;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    points.push_back(c + q.toRotationMatrix() * r.cwiseProduct(u));
  }
  return points;
}

struct NamedMesh {
  std::string name;
  Points points;
  std::vector<ovoid::Triangle> triangles;
};

// The test meshes: the generated head (small frequency), a random cloud, a box with interior
// points, a needle-like cloud (1:1000) far from the origin, and a cloud of uneven density.
std::vector<NamedMesh> test_meshes() {
  std::vector<NamedMesh> meshes;
  const ovoid::assets::HeadMesh head = ovoid::assets::make_head_mesh(12, kSeed);
  meshes.push_back({"head (2880 triangles)", head.vertices, head.triangles});

  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(-1, 1);
  NamedMesh cloud{"random cloud", {}, {}};
  for (int i = 0; i < 500; ++i) cloud.points.emplace_back(3 * u(rng), u(rng), 0.5 * u(rng));
  meshes.push_back(cloud);

  NamedMesh box{"box with interior points", {}, {}};
  for (int i = 0; i < 8; ++i)
    box.points.emplace_back(i & 1 ? 2 : -2, i & 2 ? 1 : -1, i & 4 ? 3 : -3);
  for (int i = 0; i < 40; ++i) box.points.emplace_back(u(rng), 0.5 * u(rng), u(rng));
  meshes.push_back(box);

  NamedMesh needle{"needle 1:1000 at offset 1e6", {}, {}};
  const Eigen::Quaterniond q = random_rotation(rng);
  for (int i = 0; i < 300; ++i) {
    needle.points.push_back(Eigen::Vector3d(1e6, -2e6, 5e5) +
                            q * Eigen::Vector3d(1000 * u(rng), u(rng), u(rng)));
  }
  meshes.push_back(needle);

  NamedMesh uneven{"uneven density", {}, {}};
  for (int i = 0; i < 400; ++i) uneven.points.emplace_back(u(rng), u(rng), u(rng));
  for (int i = 0; i < 400; ++i)
    uneven.points.emplace_back(0.8 + 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
  meshes.push_back(uneven);
  return meshes;
}

}  // namespace

TEST_CASE("mvee of a box's corners is the box's circumscribed ellipsoid", "[fit][mvee]") {
  // Premise: the MVEE is affinely equivariant, and the MVEE of the cube's 8 corners is the
  // sphere through them (by symmetry), so the box's is the ellipsoid with semi-axes √3 (a, b, c).
  const Eigen::Vector3d half(4, 2, 1), c(1, -2, 3);
  Points points;
  for (int i = 0; i < 8; ++i)
    points.push_back(
        c + Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1).cwiseProduct(half));
  const ovoid::MveeResult r = ovoid::minimum_volume_ellipsoid(points);
  CHECK(r.converged);
  const Eigen::Vector3d expected = std::sqrt(3.0) * half;
  for (int k = 0; k < 3; ++k) CHECK_THAT(r.ellipsoid.radii()(k), WithinRel(expected(k), 1e-6));
  CHECK((r.ellipsoid.center() - c).norm() < 1e-6);
  CHECK(ovoid::test::count_outside_exactly(r.ellipsoid, points) == 0);
}

TEST_CASE("mvee of the six points ±r_i e_i is the ellipsoid with semi-axes r", "[fit][mvee]") {
  const Eigen::Vector3d r(5, 3, 0.5);
  Points points;
  for (int k = 0; k < 3; ++k) {
    points.push_back(r(k) * Eigen::Vector3d::Unit(k));
    points.push_back(-r(k) * Eigen::Vector3d::Unit(k));
  }
  const ovoid::MveeResult m = ovoid::minimum_volume_ellipsoid(points);
  CHECK(m.converged);
  for (int k = 0; k < 3; ++k) CHECK_THAT(m.ellipsoid.radii()(k), WithinRel(r(k), 1e-6));
  CHECK(m.ellipsoid.center().norm() < 1e-6);
}

TEST_CASE("mvee recovers an ellipsoid from points sampled on its surface", "[fit][mvee]") {
  // Premise: points on the surface of E whose directions spread over the sphere have E as their
  // MVEE (John's condition holds for the weights of a dense, spread sample). The tolerance 1e-6
  // is the issue's; kMveeTolerance = 1e-10 bounds the volume gap by ~2e-10.
  std::cout << "mvee surface sample: seed " << kSeed << '\n';
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> aspect(1, 10), offset(-100, 100);
  double max_aspect = 1, min_aspect = 10;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector3d r(1, aspect(rng), aspect(rng));
    const Eigen::Quaterniond q = random_rotation(rng);
    const Eigen::Vector3d c(offset(rng), offset(rng), offset(rng));
    const Points points = sample_surface(rng, c, q, r, 400);
    const double a = r.maxCoeff() / r.minCoeff();
    max_aspect = std::max(max_aspect, a);
    min_aspect = std::min(min_aspect, a);
    const ovoid::MveeResult m = ovoid::minimum_volume_ellipsoid(points);
    CAPTURE(trial, r.transpose(), m.iterations, m.rounds, m.gap);
    REQUIRE(m.converged);
    const Eigen::Vector3d expected = sorted_descending(r);
    for (int k = 0; k < 3; ++k) CHECK_THAT(m.ellipsoid.radii()(k), WithinRel(expected(k), 1e-6));
    CHECK((m.ellipsoid.center() - c).norm() < 1e-6 * r.maxCoeff());
    // The axes: each recovered axis is parallel to the true axis of the same semi-axis.
    for (int k = 0; k < 3; ++k) {
      int truth = 0;
      for (int i = 0; i < 3; ++i) {
        if (r(i) == expected(k)) truth = i;
      }
      const double cosine =
          std::abs(m.ellipsoid.rotation().col(k).dot(q.toRotationMatrix().col(truth)));
      CHECK(cosine > 1 - 1e-6);
    }
  }
  // The sample is representative: nearly round and strongly elongated ellipsoids both occur.
  CHECK(min_aspect < 3);
  CHECK(max_aspect > 8);
}

TEST_CASE("every method encloses every vertex exactly", "[fit]") {
  for (const NamedMesh& mesh : test_meshes()) {
    const std::vector<ovoid::FitMethod> all(std::begin(ovoid::kAllFitMethods),
                                            std::end(ovoid::kAllFitMethods));
    for (const ovoid::FitResult& r : ovoid::fit_methods(all, mesh.points, mesh.triangles)) {
      CAPTURE(mesh.name, ovoid::to_string(r.method));
      CHECK(ovoid::test::count_outside_exactly(r.ellipsoid, mesh.points) == 0);
      CHECK(r.converged);
      CHECK(std::isfinite(r.volume));
      CHECK(r.ellipsoid.radii()(0) >= r.ellipsoid.radii()(1));
      CHECK(r.ellipsoid.radii()(1) >= r.ellipsoid.radii()(2));
      CHECK(r.ellipsoid.orientation().w() >= 0);
    }
  }
}

TEST_CASE("the exact test agrees with the ellipsoid's rotation", "[fit]") {
  // The oracle's P(q)/|q|^2 is the Ellipsoid's rotation (guards a transposed oracle).
  std::mt19937 rng(kSeed);
  const Eigen::Quaterniond q(0.3, -1.2, 0.4, 2.0);  // not unit on purpose
  const ovoid::Ellipsoid e(Eigen::Vector3d(1, 2, 3), q, Eigen::Vector3d(3, 2, 1));
  const ovoid::test::ExactEllipsoid exact(e);
  const double n = q.squaredNorm();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) CHECK_THAT(exact.p(i, j) / n, WithinAbs(e.rotation()(i, j), 1e-15));
  }
  // Just inside and just outside along each axis.
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = e.rotation().col(k) * e.radii()(k);
    CHECK(exact.contains(e.center() + (1 - 1e-9) * axis));
    CHECK_FALSE(exact.contains(e.center() + (1 + 1e-9) * axis));
  }
}

TEST_CASE("the MVEE's volume is at most every other method's", "[fit]") {
  // Premise: every method's ellipsoid encloses the points, so its volume is at least the true
  // minimum V*; the MVEE reported is within (1 + ε)^2 (1 + margin)^3 of V*, ε = kMveeTolerance.
  const double slack =
      std::pow(1 + ovoid::kMveeTolerance, 2) * std::pow(1 + 4 * ovoid::kFitEnclosureMargin, 3);
  for (const NamedMesh& mesh : test_meshes()) {
    const std::vector<ovoid::FitMethod> all(std::begin(ovoid::kAllFitMethods),
                                            std::end(ovoid::kAllFitMethods));
    const std::vector<ovoid::FitResult> results =
        ovoid::fit_methods(all, mesh.points, mesh.triangles);
    double mvee = 0;
    for (const ovoid::FitResult& r : results) {
      if (r.method == ovoid::FitMethod::Mvee) mvee = r.volume;
    }
    for (const ovoid::FitResult& r : results) {
      CAPTURE(mesh.name, ovoid::to_string(r.method), r.volume, mvee);
      CHECK(mvee <= r.volume * slack);
      REQUIRE(r.mvee_ratio);
      CHECK_THAT(*r.mvee_ratio, WithinRel(r.volume / mvee, 1e-15));
    }
  }
}

TEST_CASE("fits are invariant under a rigid motion of the mesh", "[fit]") {
  // Premise: every method is built from rigid-motion-equivariant quantities (means, covariances,
  // hulls, projections, the MVEE), so moving the mesh moves the ellipsoid: the same semi-axes and
  // volume, and the centre moved. Tolerances: 1e-9 relative for the direct methods (rounding of
  // the moments and eigenvectors), 1e-6 for the MVEE (its convergence tolerance).
  std::cout << "rigid motion: seed " << kSeed << '\n';
  std::mt19937 rng(kSeed + 1);
  const ovoid::assets::HeadMesh head = ovoid::assets::make_head_mesh(10, kSeed);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::Quaterniond q = random_rotation(rng);
    const Eigen::Vector3d t(10 * trial + 3, -7, 2.5 * trial);
    Points moved;
    for (const Eigen::Vector3d& p : head.vertices) moved.push_back(q * p + t);
    for (ovoid::FitMethod m : ovoid::kAllFitMethods) {
      const ovoid::FitResult a = ovoid::fit(m, head.vertices, head.triangles);
      const ovoid::FitResult b = ovoid::fit(m, moved, head.triangles);
      const double tol = m == ovoid::FitMethod::Mvee ? 1e-6 : 1e-9;
      CAPTURE(trial, ovoid::to_string(m));
      for (int k = 0; k < 3; ++k)
        CHECK_THAT(b.ellipsoid.radii()(k), WithinRel(a.ellipsoid.radii()(k), tol));
      CHECK_THAT(b.volume, WithinRel(a.volume, 3 * tol));
      CHECK((b.ellipsoid.center() - (q * a.ellipsoid.center() + t)).norm() <
            tol * a.ellipsoid.radii()(0));
    }
  }
}

TEST_CASE("the thesis's corner average differs from the vertex average where valence varies",
          "[fit]") {
  // A fan whose hub sits off-centre: vertex 0 belongs to every triangle, so the corner mean is
  // pulled toward it (12 of 36 corners) while the vertex mean barely moves (1 of 13 vertices).
  Points points{{0.6, 0, 0}};
  std::vector<ovoid::Triangle> triangles;
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * M_PI * i / 12;
    points.emplace_back(std::cos(a), std::sin(a), i % 2 ? 0.3 : -0.3);
  }
  for (int i = 0; i < 12; ++i) triangles.push_back({0, 1 + i, 1 + (i + 1) % 12});
  const ovoid::FitResult corners = ovoid::fit_covariance(points, triangles);
  const ovoid::FitResult vertices = ovoid::fit_covariance_vertices(points);
  CHECK(ovoid::test::count_outside_exactly(corners.ellipsoid, points) == 0);
  CHECK(ovoid::test::count_outside_exactly(vertices.ellipsoid, points) == 0);
  const double corner_mean_x = (12 * 0.6) / 36, vertex_mean_x = 0.6 / 13;
  CHECK_THAT(corners.ellipsoid.center().x(), WithinAbs(corner_mean_x, 1e-12));
  CHECK_THAT(vertices.ellipsoid.center().x(), WithinAbs(vertex_mean_x, 1e-12));
}

TEST_CASE("the convex hull of a box with interior points has the 8 corners", "[fit][hull]") {
  Points points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1 ? 2 : -2, i & 2 ? 1 : -1, i & 4 ? 3 : -3);
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int i = 0; i < 100; ++i) points.emplace_back(2 * u(rng), u(rng), 3 * u(rng));
  const ovoid::ConvexHull hull = ovoid::convex_hull(points);
  CHECK(hull.vertices == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7});
  CHECK(hull.triangles.size() == 12);
  // Outward orientation: the signed volume of the triangulated boundary is the box's, 4·2·6 = 48.
  double volume = 0;
  for (const ovoid::Triangle& t : hull.triangles)
    volume += points[t[0]].dot(points[t[1]].cross(points[t[2]])) / 6;
  CHECK_THAT(volume, WithinRel(48.0, 1e-12));
}

TEST_CASE("flat, short or non-finite input is rejected for every method", "[fit]") {
  const Points coplanar{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.2, 0}};
  const Points collinear{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  const Points same{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
  const Points three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Points with_nan{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, NAN}};
  const Points with_inf{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, INFINITY}};
  const std::vector<std::pair<const char*, const Points*>> cases{
      {"coplanar", &coplanar}, {"collinear", &collinear}, {"equal", &same},
      {"three", &three},       {"nan", &with_nan},        {"inf", &with_inf}};
  for (const auto& [name, points] : cases) {
    for (ovoid::FitMethod m : ovoid::kAllFitMethods) {
      CAPTURE(name, ovoid::to_string(m));
      CHECK_THROWS_AS(ovoid::fit(m, *points, {}), ovoid::InputError);
    }
  }
  CHECK_THROWS_WITH(ovoid::fit_mvee(coplanar), Catch::Contains("coplanar or collinear"));
  CHECK_THROWS_WITH(ovoid::fit_mvee(with_nan),
                    Catch::Contains("point 3: coordinate is not finite"));
  CHECK_THROWS_WITH(ovoid::fit_mvee(three), Catch::Contains("at least 4"));
  const Points tetra{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  CHECK_THROWS_WITH(ovoid::fit_covariance(tetra, {{0, 1, 4}}),
                    Catch::Contains("triangle 0: vertex index 4"));
}

TEST_CASE("a tetrahedron, the smallest valid input, fits with every method", "[fit]") {
  const Points tetra{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (ovoid::FitMethod m : ovoid::kAllFitMethods) {
    CAPTURE(ovoid::to_string(m));
    const ovoid::FitResult r = ovoid::fit(m, tetra, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
    CHECK(ovoid::test::count_outside_exactly(r.ellipsoid, tetra) == 0);
  }
  // The MVEE of a regular simplex's image: the centroid is the centre.
  const ovoid::MveeResult m = ovoid::minimum_volume_ellipsoid(tetra);
  CHECK((m.ellipsoid.center() - Eigen::Vector3d::Constant(0.25)).norm() < 1e-6);
}

TEST_CASE("enclose grows a too-small ellipsoid to hold every point, shape kept", "[fit]") {
  const Points points{{3, 0, 0}, {0, 1, 0}, {0, 0, 0.5}, {-1, -1, -0.2}};
  const ovoid::Enclosure e = ovoid::enclose(
      points, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 0.1));
  CHECK(e.verified);
  CHECK(e.outside_before_grow == 3);  // (0, 1, 0) is inside the trial ellipsoid
  CHECK(ovoid::test::count_outside_exactly(e.ellipsoid, points) == 0);
  // Radii sorted descending (2, 1, 0.1 scaled), the ratio kept.
  CHECK_THAT(e.ellipsoid.radii()(0) / e.ellipsoid.radii()(1), WithinRel(2.0, 1e-12));
  CHECK_THAT(e.ellipsoid.radii()(1) / e.ellipsoid.radii()(2), WithinRel(10.0, 1e-12));
  CHECK(e.margin >= ovoid::kFitEnclosureMargin);
}

namespace {

struct PerturbationScan {
  double smallest_ratio = INFINITY;  // min over perturbations of (re-enclosing volume) / volume
  int valid = 0;
};

// Perturbs e in its own unit-sphere frame W = D^-1 Rᵀ (so that thin ellipsoids are perturbed as
// much as round ones): A = Wᵀ W becomes A' = Wᵀ (I + δ S) W and c becomes c + δ W^-1 g, with S
// symmetric and g random; A' is scaled to hold every point again, and its volume compared.
PerturbationScan scan_perturbations(const ovoid::Ellipsoid& e, const Points& points,
                                    std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  const Eigen::Matrix3d w = e.inverse_scaled_axes();
  PerturbationScan scan;
  for (double delta : {1e-2, 1e-3, 1e-4}) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::Matrix3d s;
      for (int i = 0; i < 9; ++i) s(i) = g(rng);
      const Eigen::Matrix3d inner = Eigen::Matrix3d::Identity() + delta * 0.5 * (s + s.transpose());
      if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inner).eigenvalues().minCoeff() <= 0)
        continue;
      const Eigen::Matrix3d a2 = w.transpose() * inner * w;
      const Eigen::Vector3d c2 =
          e.center() + delta * e.scaled_axes() * Eigen::Vector3d(g(rng), g(rng), g(rng));
      double worst = 0;
      for (const Eigen::Vector3d& p : points) worst = std::max(worst, (p - c2).dot(a2 * (p - c2)));
      // Volume ∝ det(A')^-1/2 worst^3/2, relative to e's det(A)^-1/2 (e holds the points at level
      // <= 1).
      scan.smallest_ratio =
          std::min(scan.smallest_ratio, std::pow(worst, 1.5) / std::sqrt(inner.determinant()));
      ++scan.valid;
    }
  }
  return scan;
}

}  // namespace

TEST_CASE("no enclosing ellipsoid near the MVEE is smaller", "[fit][mvee]") {
  // Premise: minimising the volume of an enclosing ellipsoid {x : (x - c)ᵀ A (x - c) <= 1} is a
  // convex problem in (A, A c) (log det is concave), so the MVEE is optimal iff no nearby
  // enclosing ellipsoid is smaller. This checks optimality independently of the algorithm's own
  // certificate (its κ bound). Tolerance: the reported MVEE is within (1 + 1e-10)^2 (1 + 4e-9)^3
  // of the minimum volume, so a perturbed one may undercut it by at most ~1.3e-8 relative.
  std::cout << "mvee optimality: seed " << kSeed << '\n';
  std::mt19937 rng(kSeed + 2);
  int controls = 0;
  for (const NamedMesh& mesh : test_meshes()) {
    const ovoid::MveeResult m = ovoid::minimum_volume_ellipsoid(mesh.points);
    const PerturbationScan mvee = scan_perturbations(m.ellipsoid, mesh.points, rng);
    CAPTURE(mesh.name, mvee.smallest_ratio);
    CHECK(mvee.smallest_ratio >= 1 - 1.3e-8);
    CHECK(mvee.valid >= 55);  // the sample is representative: nearly all perturbations are valid
    // The check can fail: near a hull-surface fit 1 % or more above the MVEE (all but the
    // symmetric box, where the moments give the MVEE itself), it finds smaller ellipsoids.
    const ovoid::FitResult other =
        ovoid::fit(ovoid::FitMethod::HullSurface, mesh.points, mesh.triangles);
    if (other.volume > 1.01 * m.ellipsoid.volume()) {
      CHECK(scan_perturbations(other.ellipsoid, mesh.points, rng).smallest_ratio < 1 - 1e-4);
      ++controls;
    }
  }
  CHECK(controls >= 3);
}

TEST_CASE("the MVEE converges and encloses exactly on small random sets of every shape",
          "[fit][mvee]") {
  // Uniform boxes, Gaussian clouds, integer lattice points (duplicates, exact symmetries, support
  // faces with many co-spherical points) and flattened 100 : 1 : 0.01 boxes, 4 to 63 points each.
  std::cout << "mvee small sets: seed " << kSeed << '\n';
  std::mt19937 rng(kSeed + 3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, 1);
  int fitted = 0, rejected_flat = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 4 + trial % 60, kind = trial % 4;
    Points points;
    for (int i = 0; i < n; ++i) {
      if (kind == 0) points.emplace_back(u(rng), u(rng), u(rng));
      if (kind == 1) points.emplace_back(g(rng), g(rng), g(rng));
      if (kind == 2)
        points.emplace_back(std::round(2 * u(rng)), std::round(2 * u(rng)), std::round(2 * u(rng)));
      if (kind == 3) points.emplace_back(100 * u(rng), u(rng), 0.01 * u(rng));
    }
    CAPTURE(trial, n, kind);
    try {
      ovoid::validate_fit_points(points);
    } catch (const ovoid::InputError&) {
      ++rejected_flat;  // a few tiny lattice sets are coplanar
      continue;
    }
    const ovoid::MveeResult m = ovoid::minimum_volume_ellipsoid(points);
    CHECK(m.converged);
    CHECK(m.gap <= ovoid::kMveeTolerance);
    CHECK(ovoid::test::count_outside_exactly(m.ellipsoid, points) == 0);
    ++fitted;
  }
  std::cout << "  " << fitted << " sets fitted, " << rejected_flat << " rejected as flat\n";
  CHECK(fitted >= 380);  // the sample is representative: nearly every set is solid
}
