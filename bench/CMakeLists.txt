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
