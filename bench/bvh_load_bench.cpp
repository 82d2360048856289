// BVH load speed (issue 15): ovoid's own reader against assimp's on the same files, in MB/s of
// file read. Run: build/bench/bvh_load_bench [--benchmark_filter=...]
//   BM_OvoidRead/<clip>       anim::read_bvh: the text checked and every value parsed (double)
//   BM_OvoidCharacter/<clip>  anim::import_character: what `ovoid check` does (read_bvh, then the
//                             skeleton and the clip's keys)
//   BM_Assimp/<clip>          Assimp::Importer::ReadFile alone (float), what import_character ran
//                             for a BVH before issue 15 (after its own validation pass, and before
//                             converting the keys): a lower bound of that route's cost
// The clips come from ../shared/data (OVOID_SHARED_DATA overrides); a missing clip skips its
// benchmarks with a message. bytes_per_second is the file's size over the time.
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "anim/bvh.h"
#include "anim/import.h"

namespace {

namespace fs = std::filesystem;

fs::path data_dir() {
  if (const char* env = std::getenv("OVOID_SHARED_DATA"); env && *env) return env;
  return fs::path(OVOID_SOURCE_DIR) / ".." / "shared" / "data";
}

template <class Load>
void run(benchmark::State& state, const fs::path& path, Load load) {
  if (!fs::exists(path)) {
    state.SkipWithError(("shared data file " + path.string() + " is absent").c_str());
    return;
  }
  const auto bytes = static_cast<int64_t>(fs::file_size(path));
  for (auto _ : state) load(path.string());
  state.SetBytesProcessed(bytes * static_cast<int64_t>(state.iterations()));
}

}  // namespace

int main(int argc, char** argv) {
  for (const char* clip : {"cmu_01_01_forward_jumps.bvh", "cmu_131_01_mj_start_walk_stop.bvh",
                           "cmu_60_10_salsa_lead_scaled.bvh", "boxing_toes.bvh"}) {
    const fs::path path = data_dir() / clip;
    const std::string name = fs::path(clip).stem().string();
    benchmark::RegisterBenchmark(("BM_OvoidRead/" + name).c_str(), [path](benchmark::State& s) {
      run(s, path, [](const std::string& p) {
        benchmark::DoNotOptimize(ovoid::anim::read_bvh(p).values.data());
      });
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_OvoidCharacter/" + name).c_str(), [path](
                                                                            benchmark::State& s) {
      run(s, path, [](const std::string& p) {
        benchmark::DoNotOptimize(ovoid::anim::import_character(p).clips.data());
      });
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_Assimp/" + name).c_str(), [path](benchmark::State& s) {
      run(s, path, [](const std::string& p) {
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(p, 0);
        if (scene == nullptr) throw std::runtime_error(importer.GetErrorString());
        benchmark::DoNotOptimize(scene->mAnimations);
      });
    })->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
