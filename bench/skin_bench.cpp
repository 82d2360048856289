// Benchmarks of the skin layer (issue 12) on the shared characters: time per frame of deform +
// certified bound + confirmation (anim/skin_check.h), the brute force beside it, and the
// ellipsoid-only answer. Run: build/bench/skin_bench [--benchmark_filter=...]
// The characters come from ../shared/data (OVOID_SHARED_DATA overrides); a missing one skips its
// benchmarks with a message. Frames cycle through every frame of every animation of the file.
//   BM_SkinFrame/<character>          check_skin_frame with depth (items = frames)
//   BM_SkinFrameNoDepth/<character>   the same without the depth flood
//   BM_SkinStages/<character>         deform, bound, refit-all (for the break-down), per frame
//   BM_SkinBruteForce/<character>     every triangle pair of every checked region pair, one frame
//   BM_EllipsoidsOnly/<character>     today's answer: the bind-fitted rig ellipsoids placed and
//                                     classified for the same region pairs
// <character>: robot (robot_expressive.glb, 3.2k triangles), robot30k (its every triangle split
// into 9, 29.1k triangles, testkit/skin_shapes.h subdivide), cesium (cesium_man.glb, 4.7k).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include "anim/rig.h"
#include "anim/skin.h"
#include "anim/skin_check.h"
#include "core/classify.h"
#include "testkit/skin_brute_force.h"
#include "testkit/skin_shapes.h"

namespace {

namespace fs = std::filesystem;
using namespace ovoid::anim;

fs::path data_dir() {
  if (const char* env = std::getenv("OVOID_SHARED_DATA"); env && *env) return env;
  return fs::path(OVOID_SOURCE_DIR) / ".." / "shared" / "data";
}

struct Loaded {
  Character character;
  Rig rig;
  SkinChecker checker;
  std::vector<std::vector<Eigen::Affine3d>> frames;  ///< every frame of every animation
};

Loaded* load(const std::string& which) {
  static std::map<std::string, std::unique_ptr<Loaded>> cache;
  if (auto it = cache.find(which); it != cache.end()) return it->second.get();
  const std::string file = which == "cesium" ? "cesium_man.glb" : "robot_expressive.glb";
  const fs::path p = data_dir() / file;
  std::unique_ptr<Loaded> l;
  if (fs::exists(p)) {
    l = std::make_unique<Loaded>();
    l->character = import_character(p.string());
    l->rig = build_rig(l->character, RigKind::Auto);
    Skin skin = import_skin(p.string(), l->character);
    if (which == "robot30k") skin = ovoid::test::subdivide(skin, 3, l->character.skeleton.size());
    l->checker = prepare_skin_checker(l->character, l->rig, std::move(skin));
    for (const Clip& clip : l->character.clips) {
      for (int k = 0; k < clip.frame_count(); ++k) {
        l->frames.push_back(forward_kinematics(
            l->character.skeleton, sample(l->character.skeleton, clip, clip.start + k / clip.fps)));
      }
    }
  }
  return cache.emplace(which, std::move(l)).first->second.get();
}

void label(benchmark::State& state, const Loaded& l) {
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = static_cast<double>(l.checker.skin.triangles.size());
  state.counters["pairs"] = static_cast<double>(l.checker.pairs.size());
}

void BM_SkinFrame(benchmark::State& state, const std::string& which, bool depth) {
  Loaded* l = load(which);
  if (l == nullptr) return state.SkipWithError("shared data absent");
  size_t f = 0;
  long hits = 0, confirmed = 0, tests = 0;
  for (auto _ : state) {
    const SkinFrameResult r = check_skin_frame(l->checker, l->frames[f], depth);
    hits += static_cast<long>(r.hits.size());
    confirmed += r.stats.confirmed;
    tests += r.stats.triangle_tests;
    benchmark::DoNotOptimize(r.hits.data());
    f = (f + 1) % l->frames.size();
  }
  label(state, *l);
  state.counters["hits/frame"] = benchmark::Counter(hits, benchmark::Counter::kAvgIterations);
  state.counters["confirmed/frame"] =
      benchmark::Counter(confirmed, benchmark::Counter::kAvgIterations);
  state.counters["tri_tests/frame"] = benchmark::Counter(tests, benchmark::Counter::kAvgIterations);
}

void BM_SkinStages(benchmark::State& state, const std::string& which) {
  Loaded* l = load(which);
  if (l == nullptr) return state.SkipWithError("shared data absent");
  SkinChecker& c = l->checker;
  size_t f = 0;
  for (auto _ : state) {
    deform(c.skin, l->frames[f], c.positions);
    for (size_t r = 0; r < c.skin.regions.size(); ++r) {
      const RegionBound b =
          bound_region(world_ellipsoid(l->frames[f][c.bounds[r].joint], c.bounds[r]),
                       c.skin.regions[r], c.positions);
      benchmark::DoNotOptimize(b.grow);
    }
    for (RegionTree& t : c.trees) refit(t, c.skin, c.positions);
    f = (f + 1) % l->frames.size();
  }
  label(state, *l);
}

void BM_SkinBruteForce(benchmark::State& state, const std::string& which) {
  Loaded* l = load(which);
  if (l == nullptr) return state.SkipWithError("shared data absent");
  size_t f = 0;
  for (auto _ : state) {
    deform(l->checker.skin, l->frames[f], l->checker.positions);
    const auto hits =
        ovoid::test::brute_force_hits(l->checker.skin, l->checker.positions, l->checker.pairs);
    benchmark::DoNotOptimize(hits.data());
    f = (f + 97) % l->frames.size();
  }
  label(state, *l);
}

void BM_EllipsoidsOnly(benchmark::State& state, const std::string& which) {
  Loaded* l = load(which);
  if (l == nullptr) return state.SkipWithError("shared data absent");
  const SkinChecker& c = l->checker;
  std::vector<ovoid::Ellipsoid> world;
  size_t f = 0;
  for (auto _ : state) {
    world.clear();
    for (const RigEllipsoid& e : c.bounds)
      world.push_back(world_ellipsoid(l->frames[f][e.joint], e));
    int colliding = 0;
    for (const auto& [a, b] : c.pairs)
      colliding += ovoid::classify(world[a], world[b]).relation != ovoid::Relation::Separated;
    benchmark::DoNotOptimize(colliding);
    f = (f + 1) % l->frames.size();
  }
  label(state, *l);
}

}  // namespace

// Whole cycles of the frames (robot: 480 frames in 14 animations; Cesium Man: 48), so that the
// per-frame counters are the clips' averages.
BENCHMARK_CAPTURE(BM_SkinFrame, robot, std::string("robot"), true)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(4 * 480);
BENCHMARK_CAPTURE(BM_SkinFrame, robot30k, std::string("robot30k"), true)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(2 * 480);
BENCHMARK_CAPTURE(BM_SkinFrame, cesium, std::string("cesium"), true)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(40 * 48);
BENCHMARK_CAPTURE(BM_SkinFrame, robot30k_no_depth, std::string("robot30k"), false)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(2 * 480);
BENCHMARK_CAPTURE(BM_SkinStages, robot, std::string("robot"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SkinStages, robot30k, std::string("robot30k"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EllipsoidsOnly, robot, std::string("robot"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EllipsoidsOnly, robot30k, std::string("robot30k"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SkinBruteForce, robot, std::string("robot"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(BM_SkinBruteForce, cesium, std::string("cesium"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

BENCHMARK_MAIN();
