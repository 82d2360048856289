# --- fit benchmarks (issue 4) ---
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(fit_bench fit_bench.cpp)
  target_link_libraries(fit_bench PRIVATE ovoid_core ovoid_assets_meshes benchmark::benchmark ovoid_warnings)
else()
  message(STATUS "fit benchmarks: Google Benchmark not found; fit_bench is not built")
endif()
# --- end fit benchmarks ---
# --- render benchmarks ---
# Frame times of the headless renderer (issue 6): build/bench/render_bench
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE ovoid_render benchmark::benchmark ovoid_warnings)
else()
  message(STATUS "bench: Google Benchmark not found, render_bench not built")
endif()
# --- end render benchmarks ---
