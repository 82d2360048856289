// Frame times of the headless renderer (llvmpipe on this machine), issue 6's targets:
// <= 40 ms per 1280×720 frame without supersampling, <= 100 ms with 2×2, PNG encoding apart.
//
// Scenes (render/stock_scenes.h, shared with the tests and figures): 60 random ellipsoids, and a
// torus mesh of 20,000 triangles under 4 translucent ellipsoids. Wall-clock time (UseRealTime):
// llvmpipe rasterises on its own threads, so the calling thread's CPU time would undercount.
// A real clip as `ovoid render CLIP --all` draws it (view/clip_view.h: the same check, scenes and
// camera): CMU 131_01 from ../shared/data (OVOID_SHARED_DATA overrides), 31 ellipsoids, its first
// 300 frames; skipped with a message when absent. Each iteration draws the next of the 300 frames
// (posed and checked once, before timing), 300 iterations a repetition; the PNG encoding of every
// 30th frame (drawn 2×2) is timed apart.
// Run:  build/bench/render_bench --benchmark_filter='BM_Frame|BM_PngEncode'
//          --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//       build/bench/render_bench --benchmark_filter='BM_CmuClip'
//          --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//       build/bench/render_bench --benchmark_filter=BM_Clip   (one 300-frame pass, about 30 s)
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include "anim/scene.h"
#include "core/ellipsoid.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "render/stock_scenes.h"
#include "view/clip_view.h"

namespace {

using ovoid::render::Renderer;
using ovoid::render::Scene;

constexpr int kWidth = 1280, kHeight = 720;

Renderer& renderer(int supersample) {
  static std::map<int, std::unique_ptr<Renderer>> renderers;
  std::unique_ptr<Renderer>& r = renderers[supersample];
  if (!r) {
    r = std::make_unique<Renderer>(ovoid::render::RenderOptions{supersample, std::nullopt});
  }
  return *r;
}

Scene framed(Scene scene) {
  scene.camera =
      ovoid::render::frame_scene(scene, ovoid::render::CameraPreset::Iso, double(kWidth) / kHeight);
  return scene;
}

Scene ellipsoids_scene() {
  return framed(ovoid::render::ellipsoid_field(60, 60, 12.0, 1.5));
}

Scene mesh_scene() {
  Scene scene;
  scene.meshes.push_back(ovoid::render::torus_mesh(3.0, 1.0, 100, 100));  // 20,000 triangles
  for (int k = 0; k < 4; ++k) {
    const double angle = k * 1.5707963267948966;
    const ovoid::Ellipsoid e({3.0 * std::cos(angle), 0, -3.0 * std::sin(angle)},
                             Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY())),
                             {1.6, 1.3, 1.3});
    scene.ellipsoids.push_back(ovoid::render::shape_of(
        e, ovoid::render::state_color(ovoid::render::ContactState::Free), 0.4f));
  }
  return framed(scene);
}

void frame(benchmark::State& state, const Scene& scene) {
  Renderer& r = renderer(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    ovoid::render::Image image = r.render(scene, kWidth, kHeight);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.SetLabel(std::to_string(state.range(0)) + "x" + std::to_string(state.range(0)) +
                 " samples");
  state.counters["triangles"] = static_cast<double>(r.last_frame().triangles);
}

void BM_Frame_60Ellipsoids(benchmark::State& state) {
  frame(state, ellipsoids_scene());
}
void BM_Frame_Mesh20kTriangles(benchmark::State& state) {
  frame(state, mesh_scene());
}

void BM_PngEncode_1280x720(benchmark::State& state) {
  const ovoid::render::Image image = renderer(2).render(ellipsoids_scene(), kWidth, kHeight);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t> png = ovoid::render::encode_png(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
}

// --- a real clip, as `ovoid render CLIP --all` draws it ---

constexpr int kClipFrames = 300;
const char* const kClipFile = "cmu_131_01_mj_start_walk_stop.bvh";

/// The scenes of the clip's first 300 frames (empty when the file is absent), built once.
const std::vector<Scene>& clip_scenes() {
  static const std::vector<Scene> scenes = [] {
    std::vector<Scene> out;
    const char* env = std::getenv("OVOID_SHARED_DATA");
    const std::filesystem::path dir =
        env && *env ? std::filesystem::path(env)
                    : std::filesystem::path(OVOID_SOURCE_DIR) / ".." / "shared" / "data";
    const std::filesystem::path file = dir / kClipFile;
    if (!std::filesystem::exists(file)) return out;
    const ovoid::anim::Scene scene = ovoid::anim::load_scene_or_clip(file.string());
    const ovoid::view::ClipRun run = ovoid::view::check_clip(scene, 0, kClipFrames - 1, false);
    const ovoid::render::Camera camera = ovoid::view::clip_camera(
        scene, std::nullopt, run.bounds, static_cast<double>(kWidth) / kHeight);
    const std::vector<char> shown(run.result.names.size(), 1);
    for (const ovoid::view::ClipFrame& f : run.frames)
      out.push_back(ovoid::view::frame_scene_of(f, shown, false, camera, run.marker_length));
    return out;
  }();
  return scenes;
}

bool have_clip(benchmark::State& state) {
  if (clip_scenes().size() == static_cast<std::size_t>(kClipFrames)) return true;
  state.SkipWithError((std::string("shared data file ") + kClipFile +
                       " is absent or shorter than 300 frames (set OVOID_SHARED_DATA)")
                          .c_str());
  return false;
}

// Draw time of one 1280×720 frame of the clip (Arg: supersampling), frames taken in turn.
void BM_CmuClipFrame(benchmark::State& state) {
  if (!have_clip(state)) return;
  Renderer& r = renderer(static_cast<int>(state.range(0)));
  std::size_t f = 0;
  for (auto _ : state) {
    ovoid::render::Image image = r.render(clip_scenes()[f], kWidth, kHeight);
    benchmark::DoNotOptimize(image.rgb.data());
    f = (f + 1) % clip_scenes().size();
  }
  state.SetLabel(std::to_string(clip_scenes().front().ellipsoids.size()) + " ellipsoids, " +
                 std::to_string(state.range(0)) + "x" + std::to_string(state.range(0)) +
                 " samples");
}

// PNG encoding of the clip's frames (drawn with 2×2 supersampling before timing), in turn.
void BM_CmuClipPngEncode(benchmark::State& state) {
  if (!have_clip(state)) return;
  static const std::vector<ovoid::render::Image> images = [] {
    std::vector<ovoid::render::Image> out;
    for (int f = 0; f < kClipFrames; f += 30)
      out.push_back(renderer(2).render(clip_scenes()[f], kWidth, kHeight));
    return out;
  }();
  std::size_t f = 0, bytes = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t> png = ovoid::render::encode_png(images[f]);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
    f = (f + 1) % images.size();
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
}

// A 300-frame clip: the 60 ellipsoids turning about the scene's centre, each frame rendered with
// 2×2 supersampling and encoded to PNG (in memory). One iteration; the counter is per frame.
void BM_Clip300FramesToPng(benchmark::State& state) {
  const Scene base = ellipsoids_scene();
  Renderer& r = renderer(2);
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    for (int f = 0; f < 300; ++f) {
      Scene scene = base;
      const Eigen::Matrix3d turn =
          Eigen::AngleAxisd(0.01 * f, Eigen::Vector3d::UnitY()).toRotationMatrix();
      for (ovoid::render::EllipsoidShape& e : scene.ellipsoids) {
        e.center = turn * e.center;
        e.rotation = turn * e.rotation;
      }
      const std::vector<std::uint8_t> png =
          ovoid::render::encode_png(r.render(scene, kWidth, kHeight));
      benchmark::DoNotOptimize(png.data());
    }
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // Wall-clock milliseconds per frame (render + encode), averaged over the iterations.
  state.counters["ms_per_frame"] = ms / (300.0 * static_cast<double>(state.iterations()));
}

}  // namespace

BENCHMARK(BM_Frame_60Ellipsoids)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame_Mesh20kTriangles)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PngEncode_1280x720)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CmuClipFrame)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(300)  // each repetition: the 300 frames once
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_CmuClipPngEncode)->Iterations(10)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Clip300FramesToPng)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("renderer", renderer(1).description());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
