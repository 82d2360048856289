// Benchmarks of `ovoid check`'s frame loop (anim/check.h) on the shared clips, and of the broad
// phase against brute force. Run: build/bench/check_bench [--benchmark_filter=...]
// The clips come from ../shared/data (OVOID_SHARED_DATA overrides); a missing clip skips its
// benchmarks with a message.
//   BM_CheckClip/<clip>        the whole clip, per frame (items = frames)
//   BM_CheckMode/<clip>/M      issue 14: continuous (M = 0) against --discrete (M = 1)
//   BM_CheckLooped131          CMU 131_01 looped to 10,000 frames, checked once per iteration
//                              (the target: <= 0.1 s after loading)
//   BM_CheckSalsaPair          the two salsa dancers in one scene (86 ellipsoids)
//   BM_CheckFourCharacters     four characters (131_01, 131_02, both salsa) side by side
//   BM_CheckCrowd/T            eight 131_01 walkers crowded together (~1,000 pairs a frame), on
//                              T threads (CheckOptions::threads), wall time
//   BM_BroadPhase{Sweep,Brute} the boxes of every frame of a clip: pairs found per frame, time
//   BM_LongRun100kFrames       issue 7: CMU 131_01 looped to 100,000 frames, checked once
//   BM_LongRun1000Ellipsoids   issue 7: 131_01 with its rig grown to 1,000 ellipsoids (random
//                              extra ellipsoids on its bones, seed 7001), the whole clip
//   Both report the resident set (VmRSS) at 10 %, 50 % and 100 % of the frames and the peak
//   (VmHWM), in MiB: flat figures show that memory does not grow with the frames checked.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include "anim/check.h"
#include "anim/scene.h"
#include "core/broadphase.h"

namespace {

namespace fs = std::filesystem;
using namespace ovoid::anim;

fs::path data_dir() {
  if (const char* env = std::getenv("OVOID_SHARED_DATA"); env && *env) return env;
  return fs::path(OVOID_SOURCE_DIR) / ".." / "shared" / "data";
}

/// Loaded scenes, cached across benchmarks (loading is not measured).
const Scene* clip_scene(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Scene>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  const fs::path p = data_dir() / name;
  std::unique_ptr<Scene> scene;
  if (fs::exists(p)) scene = std::make_unique<Scene>(scene_from_clip(p.string()));
  return cache.emplace(name, std::move(scene)).first->second.get();
}

/// The clip repeated end to end until it has at least `frames` frames at its own rate.
Clip looped(const Clip& clip, int frames) {
  Clip out = clip;
  const double period = clip.duration + 1.0 / clip.fps;
  const int copies = (frames + clip.frame_count() - 1) / clip.frame_count();
  for (size_t j = 0; j < out.tracks.size(); ++j) {
    auto repeat = [&](auto& dst, const auto& src) {
      dst.times.clear();
      dst.values.clear();
      if (src.times.size() <= 1) {
        dst = src;
        return;
      }
      for (int c = 0; c < copies; ++c) {
        for (size_t k = 0; k < src.times.size(); ++k) {
          dst.times.push_back(src.times[k] + c * period);
          dst.values.push_back(src.values[k]);
        }
      }
      detect_uniform_spacing(dst);
    };
    repeat(out.tracks[j].translation, clip.tracks[j].translation);
    repeat(out.tracks[j].rotation, clip.tracks[j].rotation);
    repeat(out.tracks[j].scale, clip.tracks[j].scale);
  }
  out.duration = copies * period - 1.0 / clip.fps;
  return out;
}

void report(benchmark::State& state, const CheckResult& r) {
  state.counters["frames"] = r.frames;
  state.counters["ellipsoids"] = static_cast<double>(r.names.size());
  state.counters["candidates/frame"] = static_cast<double>(r.stats.candidate_pairs) / r.frames;
  state.counters["classified/frame"] = static_cast<double>(r.stats.classified) / r.frames;
}

void run_check(benchmark::State& state, const Scene& scene, const CheckOptions& options) {
  CheckResult last;
  for (auto _ : state) {
    last = check_scene(scene, options);
    benchmark::DoNotOptimize(last.collisions.data());
  }
  report(state, last);
  state.SetItemsProcessed(state.iterations() * last.frames);
}

void BM_CheckClip(benchmark::State& state, const std::string& name) {
  const Scene* scene = clip_scene(name);
  if (!scene) {
    state.SkipWithError(("shared data file " + name + " is absent").c_str());
    return;
  }
  run_check(state, *scene, {});
}

/// Issue 14's target: the default (continuous) check against --discrete on one shared BVH clip,
/// state.range(0) = 1 for --discrete; run both of a clip in the same process, e.g.
/// --benchmark_filter=BM_CheckMode --benchmark_repetitions=9
/// --benchmark_enable_random_interleaving=true (bench/continuous_wall.sh prints the medians'
/// ratios).
void BM_CheckMode(benchmark::State& state, const std::string& name) {
  const Scene* scene = clip_scene(name);
  if (!scene) {
    state.SkipWithError(("shared data file " + name + " is absent").c_str());
    return;
  }
  CheckOptions options;
  options.discrete = state.range(0) == 1;
  run_check(state, *scene, options);
}

/// CMU 131_01 looped to 10,000 frames; state.range(0) = 1: --discrete (the sampled frames only).
void BM_CheckLooped131(benchmark::State& state) {
  const Scene* base = clip_scene("cmu_131_01_mj_start_walk_stop.bvh");
  if (!base) {
    state.SkipWithError("shared data file cmu_131_01_mj_start_walk_stop.bvh is absent");
    return;
  }
  Scene scene = *base;
  scene.characters[0].clip_data = looped(base->characters[0].clip_data, 10000);
  CheckOptions options;
  options.last_frame = 9999;
  options.discrete = state.range(0) == 1;
  run_check(state, scene, options);
}

Scene multi(const std::vector<std::string>& names) {
  Scene scene;
  scene.path = "multi";
  double x = 0;
  for (const std::string& name : names) {
    const Scene* s = clip_scene(name);
    if (!s) return Scene{};
    SceneCharacter c = s->characters[0];
    c.name = fs::path(name).stem().string();
    // CMU units are about 5.6 cm; the salsa clips are in metres: bring both to metres.
    if (name.rfind("cmu_131", 0) == 0) c.scale = 0.0564;
    c.translation = Eigen::Vector3d(x, 0, 0);
    x += name.find("salsa") != std::string::npos ? 0.0 : 1.5;  // the dancers share one floor
    scene.characters.push_back(c);
  }
  return scene;
}

void BM_CheckSalsaPair(benchmark::State& state) {
  const Scene scene =
      multi({"cmu_60_10_salsa_lead_scaled.bvh", "cmu_61_10_salsa_follow_scaled.bvh"});
  if (scene.characters.size() != 2) {
    state.SkipWithError("the salsa clips are absent");
    return;
  }
  run_check(state, scene, {});
}

void BM_CheckFourCharacters(benchmark::State& state) {
  const Scene scene =
      multi({"cmu_131_01_mj_start_walk_stop.bvh", "cmu_131_02_mj_start_walk_stop.bvh",
             "cmu_60_10_salsa_lead_scaled.bvh", "cmu_61_10_salsa_follow_scaled.bvh"});
  if (scene.characters.size() != 4) {
    state.SkipWithError("shared clips are absent");
    return;
  }
  CheckOptions options;
  options.last_frame = 993;  // the shortest clip
  run_check(state, scene, options);
}

/// A crowd: eight copies of CMU 131_01 a few centimetres apart (10 % of the body's size between
/// neighbours, each turned a little), so that a frame holds about 1,000 checked pairs across the
/// characters; checked discretely on state.range(0) threads (CheckOptions::threads: the frame's
/// pairs split among them). Wall time (UseRealTime).
void BM_CheckCrowd(benchmark::State& state) {
  const Scene* base = clip_scene("cmu_131_01_mj_start_walk_stop.bvh");
  if (!base) {
    state.SkipWithError("shared data file cmu_131_01_mj_start_walk_stop.bvh is absent");
    return;
  }
  Scene scene = *base;
  scene.characters.clear();
  for (int c = 0; c < 8; ++c) {
    SceneCharacter one = base->characters[0];
    one.name = "walker" + std::to_string(c);
    one.translation = Eigen::Vector3d(1.5 * c, 0.0, 1.0 * c);  // CMU units: ~17 a body height
    one.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * c, Eigen::Vector3d::UnitY()));
    scene.characters.push_back(one);
  }
  CheckOptions options;
  options.discrete = true;
  options.threads = static_cast<int>(state.range(0));
  run_check(state, scene, options);
}

/// Every frame's boxes of a scene (recorded once).
const std::vector<std::vector<ovoid::Aabb>>* frame_boxes(const std::string& key,
                                                         const Scene& scene) {
  static std::map<std::string, std::vector<std::vector<ovoid::Aabb>>> cache;
  auto it = cache.find(key);
  if (it != cache.end()) return &it->second;
  std::vector<std::vector<ovoid::Aabb>> frames;
  CheckOptions options;
  options.observe = [&](int, const std::vector<std::vector<Eigen::Affine3d>>&,
                        const std::vector<ovoid::Ellipsoid>& world) {
    std::vector<ovoid::Aabb> boxes;
    for (const ovoid::Ellipsoid& e : world) boxes.push_back(e.aabb());
    frames.push_back(boxes);
  };
  check_scene(scene, options);
  return &cache.emplace(key, std::move(frames)).first->second;
}

const Scene* broad_phase_scene(int which) {
  static std::unique_ptr<Scene> four;
  if (which == 0) return clip_scene("cmu_131_01_mj_start_walk_stop.bvh");
  if (!four) {
    four = std::make_unique<Scene>(
        multi({"cmu_131_01_mj_start_walk_stop.bvh", "cmu_131_02_mj_start_walk_stop.bvh",
               "cmu_60_10_salsa_lead_scaled.bvh", "cmu_61_10_salsa_follow_scaled.bvh"}));
  }
  return four->characters.size() == 4 ? four.get() : nullptr;
}

void BM_BroadPhaseSweep(benchmark::State& state) {
  const Scene* scene = broad_phase_scene(static_cast<int>(state.range(0)));
  if (!scene) {
    state.SkipWithError("shared clips are absent");
    return;
  }
  const auto* frames = frame_boxes(std::to_string(state.range(0)), *scene);
  ovoid::SweepAndPrune sweep;
  size_t k = 0;
  long pairs = 0;
  for (auto _ : state) {
    const std::vector<ovoid::BoxPair>& found = sweep.update((*frames)[k]);
    pairs += static_cast<long>(found.size());
    k = (k + 1) % frames->size();
  }
  state.counters["boxes"] = static_cast<double>((*frames)[0].size());
  state.counters["pairs/frame"] = static_cast<double>(pairs) / state.iterations();
  state.SetItemsProcessed(state.iterations());
}

void BM_BroadPhaseBrute(benchmark::State& state) {
  const Scene* scene = broad_phase_scene(static_cast<int>(state.range(0)));
  if (!scene) {
    state.SkipWithError("shared clips are absent");
    return;
  }
  const auto* frames = frame_boxes(std::to_string(state.range(0)), *scene);
  size_t k = 0;
  long pairs = 0;
  for (auto _ : state) {
    const std::vector<ovoid::BoxPair> found = ovoid::brute_force_pairs((*frames)[k]);
    pairs += static_cast<long>(found.size());
    benchmark::DoNotOptimize(found.data());
    k = (k + 1) % frames->size();
  }
  state.counters["boxes"] = static_cast<double>((*frames)[0].size());
  state.counters["pairs/frame"] = static_cast<double>(pairs) / state.iterations();
  state.SetItemsProcessed(state.iterations());
}

/// A field of /proc/self/status ("VmRSS", "VmHWM") in MiB; 0 when unreadable.
double status_mib(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field + ":", 0) == 0) {
      std::istringstream words(line.substr(field.size() + 1));
      double kib = 0;
      words >> kib;
      return kib / 1024.0;
    }
  }
  return 0.0;
}

/// One check of the whole range with the resident set sampled every tenth of the frames.
void run_long(benchmark::State& state, const Scene& scene, CheckOptions options, int frames) {
  std::vector<double> rss;
  options.progress_every = std::max(1, frames / 10);
  options.progress = [&](int, int) { rss.push_back(status_mib("VmRSS")); };
  CheckResult last;
  for (auto _ : state) {
    rss.clear();
    last = check_scene(scene, options);
    benchmark::DoNotOptimize(last.collisions.data());
  }
  report(state, last);
  state.SetItemsProcessed(state.iterations() * last.frames);
  if (rss.size() >= 10) {
    state.counters["rss_10pct_MiB"] = rss[0];
    state.counters["rss_50pct_MiB"] = rss[4];
    state.counters["rss_100pct_MiB"] = rss[9];
  }
  state.counters["peak_rss_MiB"] = status_mib("VmHWM");
}

void BM_LongRun100kFrames(benchmark::State& state) {
  const Scene* base = clip_scene("cmu_131_01_mj_start_walk_stop.bvh");
  if (!base) {
    state.SkipWithError("shared data file cmu_131_01_mj_start_walk_stop.bvh is absent");
    return;
  }
  Scene scene = *base;
  scene.characters[0].clip_data = looped(base->characters[0].clip_data, 100000);
  CheckOptions options;
  options.last_frame = 99999;
  run_long(state, scene, options, 100000);
}

void BM_LongRun1000Ellipsoids(benchmark::State& state) {
  const Scene* base = clip_scene("cmu_131_01_mj_start_walk_stop.bvh");
  if (!base) {
    state.SkipWithError("shared data file cmu_131_01_mj_start_walk_stop.bvh is absent");
    return;
  }
  Scene scene = *base;
  Rig& rig = scene.characters[0].rig;
  const std::vector<RigEllipsoid> bones = rig.ellipsoids;
  std::mt19937_64 random(7001);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::map<std::string, int> count;
  while (rig.ellipsoids.size() < 1000) {
    RigEllipsoid e = bones[random() % bones.size()];
    const double size = e.radii.maxCoeff();
    e.center += Eigen::Vector3d(unit(random), unit(random), unit(random)) * size;
    e.radii *= 0.3 + 0.2 * (unit(random) + 1.0);
    e.rotation =
        Eigen::Quaterniond(Eigen::Vector4d(unit(random), unit(random), unit(random), unit(random)))
            .normalized();
    e.name = e.name + "#" + std::to_string(++count[e.name]);
    rig.ellipsoids.push_back(e);
  }
  const int frames = scene.characters[0].clip_data.frame_count();
  run_long(state, scene, {}, frames);
}

}  // namespace

BENCHMARK_CAPTURE(BM_CheckClip, cmu_01_01, std::string("cmu_01_01_forward_jumps.bvh"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckClip, cmu_131_01, std::string("cmu_131_01_mj_start_walk_stop.bvh"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckClip, boxing, std::string("boxing_toes.bvh"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckClip, salsa_lead, std::string("cmu_60_10_salsa_lead_scaled.bvh"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckClip, bcn_epileptic, std::string("bcn_epileptic.x"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CheckLooped131)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckMode, cmu_01_01, std::string("cmu_01_01_forward_jumps.bvh"))
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckMode, cmu_131_01, std::string("cmu_131_01_mj_start_walk_stop.bvh"))
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckMode, cmu_131_02, std::string("cmu_131_02_mj_start_walk_stop.bvh"))
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckMode, salsa_lead, std::string("cmu_60_10_salsa_lead_scaled.bvh"))
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckMode, salsa_follow, std::string("cmu_61_10_salsa_follow_scaled.bvh"))
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckMode, boxing, std::string("boxing_toes.bvh"))
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CheckSalsaPair)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CheckFourCharacters)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CheckCrowd)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LongRun100kFrames)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_LongRun1000Ellipsoids)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_BroadPhaseSweep)->Arg(0)->Arg(1);
BENCHMARK(BM_BroadPhaseBrute)->Arg(0)->Arg(1);

BENCHMARK_MAIN();
