// Bounding-ellipsoid fits (issue 4) on the generated 200,000-triangle head (assets/meshes/
// head_mesh.h: frequency 100, seed 2026; 100,002 vertices): each thesis method, qhull's hull
// alone, and the minimum-volume ellipsoid by two routes (the active-set iteration over all
// vertices, and the same iteration on the hull's vertices); and, as the hard case, 100,000 points
// all on an ellipsoid's surface (hence all on their hull). Run with --benchmark_repetitions to get
// medians; docs/fit.md quotes them.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <random>
#include <string>

#include "assets/meshes/head_mesh.h"
#include "core/fit.h"
#include "core/hull.h"
#include "core/mvee.h"

namespace {

const ovoid::assets::HeadMesh& head() {
  static const ovoid::assets::HeadMesh mesh = ovoid::assets::make_head_mesh(100, 2026);
  return mesh;
}

const ovoid::ConvexHull& head_hull() {
  static const ovoid::ConvexHull hull = ovoid::convex_hull(head().vertices);
  return hull;
}

// 100,000 points on the surface of an ellipsoid (semi-axes 11, 10, 8; seed 2026): every point is
// on its hull, the case where qhull is slowest and the MVEE's support is large.
const std::vector<Eigen::Vector3d>& surface_cloud() {
  static const std::vector<Eigen::Vector3d> points = [] {
    std::mt19937 rng(2026);
    std::normal_distribution<double> g(0, 1);
    std::vector<Eigen::Vector3d> p;
    for (int i = 0; i < 100000; ++i) {
      const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      p.push_back(Eigen::Vector3d(11 * u.x(), 10 * u.y(), 8 * u.z()));
    }
    return p;
  }();
  return points;
}

void set_counters(benchmark::State& state) {
  state.counters["vertices"] = static_cast<double>(head().vertices.size());
  state.counters["triangles"] = static_cast<double>(head().triangles.size());
}

void BM_FitCovariance(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(ovoid::fit_covariance(head().vertices, head().triangles));
  set_counters(state);
}

void BM_FitCovarianceVertices(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ovoid::fit_covariance_vertices(head().vertices));
  set_counters(state);
}

void BM_ConvexHull(benchmark::State& state) {
  size_t hull_vertices = 0;
  for (auto _ : state) {
    const ovoid::ConvexHull hull = ovoid::convex_hull(head().vertices);
    hull_vertices = hull.vertices.size();
    benchmark::DoNotOptimize(hull_vertices);
  }
  set_counters(state);
  state.counters["hull_vertices"] = static_cast<double>(hull_vertices);
}

// The hull methods include computing the hull, as `ovoid fit` does.
void BM_FitHull(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(ovoid::fit(ovoid::FitMethod::Hull, head().vertices, head().triangles));
  set_counters(state);
}

void BM_FitWeighted(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        ovoid::fit(ovoid::FitMethod::Weighted, head().vertices, head().triangles));
  }
  set_counters(state);
}

void BM_FitHullSurface(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        ovoid::fit(ovoid::FitMethod::HullSurface, head().vertices, head().triangles));
  }
  set_counters(state);
}

// The weighting step alone, on a precomputed hull (the thesis's O(n) part).
void BM_FitWeightedGivenHull(benchmark::State& state) {
  const ovoid::ConvexHull& hull = head_hull();
  for (auto _ : state) benchmark::DoNotOptimize(ovoid::fit_weighted(head().vertices, hull));
  set_counters(state);
}

void BM_Mvee(benchmark::State& state) {
  int iterations = 0, rounds = 0, newton = 0;
  for (auto _ : state) {
    const ovoid::MveeResult r = ovoid::minimum_volume_ellipsoid(head().vertices);
    iterations = r.iterations;
    rounds = r.rounds;
    newton = r.newton_steps;
    benchmark::DoNotOptimize(r);
  }
  set_counters(state);
  state.counters["ty_steps"] = iterations;
  state.counters["rounds"] = rounds;
  state.counters["newton_steps"] = newton;
}

// The peer route: qhull first, then the same MVEE on the hull's vertices only (the grow step then
// only sees hull vertices; this route is timed, not used by ovoid fit).
void BM_MveeOnHullVertices(benchmark::State& state) {
  for (auto _ : state) {
    const ovoid::ConvexHull hull = ovoid::convex_hull(head().vertices);
    std::vector<Eigen::Vector3d> points;
    points.reserve(hull.vertices.size());
    for (int i : hull.vertices) points.push_back(head().vertices[i]);
    benchmark::DoNotOptimize(ovoid::minimum_volume_ellipsoid(points));
  }
  set_counters(state);
}

void BM_MveeSurfaceCloud(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ovoid::minimum_volume_ellipsoid(surface_cloud()));
  state.counters["vertices"] = static_cast<double>(surface_cloud().size());
}

void BM_ConvexHullSurfaceCloud(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ovoid::convex_hull(surface_cloud()));
  state.counters["vertices"] = static_cast<double>(surface_cloud().size());
}

}  // namespace

BENCHMARK(BM_FitCovariance)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitCovarianceVertices)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Mvee)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ConvexHull)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitHull)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitWeighted)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitHullSurface)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitWeightedGivenHull)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MveeOnHullVertices)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MveeSurfaceCloud)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ConvexHullSurfaceCloud)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  benchmark::AddCustomContext("machine", host);
  benchmark::AddCustomContext(
      "mesh", "generated head, frequency 100, seed 2026 (assets/meshes/head_mesh.h)");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
