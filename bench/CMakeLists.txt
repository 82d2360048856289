# --- core benchmarks ---
# Google Benchmark of ovoid's core against the peers (FCL, libccd), which are linked into bench/
# targets only, never into the library or the `ovoid` command.
find_package(benchmark REQUIRED)
find_package(fcl REQUIRED)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)

# The peers and the machine description, shared by the core benchmarks and the study.
add_library(ovoid_bench_support STATIC machine.cpp peers.cpp)
target_include_directories(ovoid_bench_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ovoid_bench_support PUBLIC ovoid_core PRIVATE fcl PkgConfig::CCD ovoid_warnings)
string(TOUPPER "${CMAKE_BUILD_TYPE}" ovoid_bench_build_type)
string(STRIP "${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${ovoid_bench_build_type}} -ffp-contract=off"
       ovoid_bench_build)
target_compile_definitions(ovoid_bench_support PRIVATE OVOID_BENCH_BUILD="${ovoid_bench_build}")

add_executable(ovoid_core_bench core_bench.cpp)
target_link_libraries(ovoid_core_bench PRIVATE ovoid_bench_support ovoid_testkit ovoid_core
                                               benchmark::benchmark ovoid_warnings)
# --- end core benchmarks ---

# --- study ---
# The run-time-against-error study (thesis ch. 5) that `ovoid bench` runs: it is looked for beside
# the `ovoid` binary, in the build tree's bench/ folder, and installed under libexec/ovoid.
add_executable(ovoid_bench_study study.cpp study_methods.cpp study_report.cpp body_study.cpp)
target_link_libraries(ovoid_bench_study PRIVATE ovoid_bench_support ovoid_io ovoid_testkit ovoid_anim
                                                ovoid_core nlohmann_json::nlohmann_json ovoid_warnings)
# The body study finds the shipped skinned character and ../shared/data from the source tree.
target_compile_definitions(ovoid_bench_study PRIVATE OVOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS ovoid_bench_study RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/ovoid)
# --- end study ---

# --- fit benchmarks (issue 4) ---
add_executable(fit_bench fit_bench.cpp)
target_link_libraries(fit_bench PRIVATE ovoid_core ovoid_assets_meshes benchmark::benchmark ovoid_warnings)
# --- end fit benchmarks ---

# --- check benchmarks ---
add_executable(check_bench check_bench.cpp)
target_link_libraries(check_bench PRIVATE ovoid_anim ovoid_core benchmark::benchmark ovoid_warnings)
target_compile_definitions(check_bench PRIVATE OVOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# --- end check benchmarks ---

# --- render benchmarks ---
# Frame times of the headless renderer (issue 6): build/bench/render_bench
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE ovoid_render ovoid_view benchmark::benchmark ovoid_warnings)
target_compile_definitions(render_bench PRIVATE OVOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# --- end render benchmarks ---

# --- body model measurement (issue 13) ---
# Frames of real mocap with a collision, segment rig and every pair vs body model and pair policy.
add_executable(ovoid_body_measure body_measure.cpp)
target_link_libraries(ovoid_body_measure PRIVATE ovoid_anim ovoid_core ovoid_warnings)
# --- end body model measurement ---
# --- skin benchmarks (issue 12) ---
# Per-frame time of the skin layer (deform, certified bound, trees, exact triangles) beside the
# brute force and the ellipsoid-only answer: build/bench/skin_bench
add_executable(skin_bench skin_bench.cpp)
target_link_libraries(skin_bench PRIVATE ovoid_skin ovoid_testkit_skin benchmark::benchmark
                                           ovoid_warnings)
target_compile_definitions(skin_bench PRIVATE OVOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# --- end skin benchmarks ---
# --- BVH load benchmark (issue 15) ---
# ovoid's BVH reader against assimp's, MB/s on the shared clips: build/bench/bvh_load_bench
add_executable(bvh_load_bench bvh_load_bench.cpp)
target_link_libraries(bvh_load_bench PRIVATE ovoid_anim assimp::assimp benchmark::benchmark
                                             ovoid_warnings)
target_compile_definitions(bvh_load_bench PRIVATE OVOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# --- end BVH load benchmark ---
# --- classify throughput (issue 15) ---
# The pair CSVs that bench/classify_throughput.sh times `ovoid classify` on.
add_executable(ovoid_make_pairs_csv make_pairs_csv.cpp)
target_link_libraries(ovoid_make_pairs_csv PRIVATE ovoid_io ovoid_testkit ovoid_core ovoid_warnings)
# --- end classify throughput ---
# --- continuous peer (issue 14) ---
# FCL's continuousCollide on every candidate pair-interval of a clip against ovoid's continuous
# report: build/bench/ccd_peer [--fps F] CLIP... (docs/continuous.md, "Against FCL").
add_executable(ccd_peer ccd_peer.cpp)
target_link_libraries(ccd_peer PRIVATE ovoid_anim ovoid_core fcl ovoid_warnings)
# --- end continuous peer ---
