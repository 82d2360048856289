# --- fit benchmarks (issue 4) ---
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(fit_bench fit_bench.cpp)
  target_link_libraries(fit_bench PRIVATE ovoid_core ovoid_assets_meshes benchmark::benchmark ovoid_warnings)
else()
  message(STATUS "fit benchmarks: Google Benchmark not found; fit_bench is not built")
endif()
# --- end fit benchmarks ---
# --- check benchmarks ---
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(check_bench check_bench.cpp)
  target_link_libraries(check_bench PRIVATE ovoid_anim ovoid_core benchmark::benchmark ovoid_warnings)
  target_compile_definitions(check_bench PRIVATE OVOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# --- end check benchmarks ---
