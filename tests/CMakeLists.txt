find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One test executable per area; each test case is registered with CTest by catch_discover_tests.
function(ovoid_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ovoid_testkit ovoid_core ovoid_warnings Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE OVOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             OVOID_TEST_CACHE="${CMAKE_CURRENT_BINARY_DIR}/cache")
  if(OVOID_SANITIZE)
    target_compile_definitions(${name} PRIVATE OVOID_SANITIZED=1)
  endif()
  # Sanitizer builds: Mesa's never-freed process state is not ovoid's leak (tests/lsan.supp).
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES SKIP_RETURN_CODE 77
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endfunction()

ovoid_test(core_tests
  core/ellipsoid_test.cpp
  core/characteristic_test.cpp
  core/roots_test.cpp
  core/exact_test.cpp
  core/classify_test.cpp
  core/classify_batch_test.cpp
  core/contact_test.cpp
  core/prefilter_test.cpp
  core/stress_test.cpp
  core/polyhedron_test.cpp
  core/broadphase_test.cpp
  core/number_text_test.cpp
)

# --- fit (issue 4): bounding ellipsoids, mesh import, the fit command ---
ovoid_test(fit_tests core/fit_test.cpp)
target_link_libraries(fit_tests PRIVATE ovoid_assets_meshes)
ovoid_test(mesh_import_tests anim/mesh_import_test.cpp)
target_link_libraries(mesh_import_tests PRIVATE ovoid_anim)
target_compile_definitions(mesh_import_tests PRIVATE OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
ovoid_test(fit_cli_tests cli/fit_cli_test.cpp)
target_link_libraries(fit_cli_tests PRIVATE ovoid_anim nlohmann_json::nlohmann_json)
target_compile_definitions(fit_cli_tests PRIVATE OVOID_EXE="$<TARGET_FILE:ovoid>"
                                                 OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(fit_cli_tests ovoid)
# The hostile-input cases (issue 17) run the binary under ulimit -v 4000000 and a timeout each
# (tests/support/cli_run.h, run_ovoid_capped).
ovoid_test(input_cli_tests cli/input_cli_test.cpp cli/hostile_cli_test.cpp)
target_link_libraries(input_cli_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(input_cli_tests PRIVATE OVOID_EXE="$<TARGET_FILE:ovoid>"
                                                   OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(input_cli_tests ovoid)
# --- end fit ---

ovoid_test(cli_tests cli/classify_cli_test.cpp cli/render_cli_test.cpp cli/render_clip_cli_test.cpp
  cli/check_cli_test.cpp cli/figures_cli_test.cpp cli/bad_input_test.cpp cli/render_loading_test.cpp
  cli/numbers_cli_test.cpp cli/demo_cli_test.cpp cli/outputs_cli_test.cpp
  cli/report_page_cli_test.cpp cli/batch_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE ovoid_cli ovoid_render nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE OVOID_EXE="$<TARGET_FILE:ovoid>"
                                             OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(cli_tests ovoid)

# The installed package works for an outside project (find_package + ovoid::core).
add_test(NAME "install: outside consumer builds against the installed package"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check -DSANITIZE=${OVOID_SANITIZE} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)

# The committed skinned character and its expected results are its generator's output, byte for byte.
set(ovoid_reach_dir ${CMAKE_CURRENT_BINARY_DIR}/tmp/make_demo_reach)
add_test(NAME "assets: make_demo_reach writes the committed demo_reach.glb and its expected results"
         COMMAND sh -c "mkdir -p '${ovoid_reach_dir}' && '$<TARGET_FILE:make_demo_reach>' '${ovoid_reach_dir}' > /dev/null && cmp '${ovoid_reach_dir}/demo_reach.glb' '${PROJECT_SOURCE_DIR}/assets/skinned/demo_reach.glb' && cmp '${ovoid_reach_dir}/demo_reach_expected.json' '${PROJECT_SOURCE_DIR}/assets/skinned/demo_reach_expected.json' && cmp '${ovoid_reach_dir}/demo_swing.glb' '${PROJECT_SOURCE_DIR}/assets/skinned/demo_swing.glb' && cmp '${ovoid_reach_dir}/demo_swing_expected.json' '${PROJECT_SOURCE_DIR}/assets/skinned/demo_swing_expected.json'")

ovoid_test(anim_tests
  anim/skeleton_test.cpp
  anim/import_test.cpp
  anim/bvh_reader_test.cpp
  anim/check_test.cpp
  anim/pair_filter_test.cpp
  anim/pose_test.cpp
  anim/narrow_test.cpp
  anim/summary_test.cpp
  anim/tolerance_test.cpp
  anim/scene_test.cpp
  anim/data_test.cpp
  anim/gltf_test.cpp
)
target_link_libraries(anim_tests PRIVATE ovoid_anim)
target_compile_definitions(anim_tests PRIVATE OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")

# FBX and glTF written by assimp's exporters from a shipped BVH, read back through ovoid.
ovoid_test(format_tests anim/format_roundtrip_test.cpp)
target_link_libraries(format_tests PRIVATE ovoid_anim assimp::assimp)
target_compile_definitions(format_tests PRIVATE OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                                                OVOID_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# --- bench cli tests ---
# `ovoid bench` runs the study program built from bench/, so this test exists only with the bench.
if(OVOID_BUILD_BENCH)
  ovoid_test(bench_cli_tests cli/bench_cli_test.cpp)
  target_link_libraries(bench_cli_tests PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(bench_cli_tests PRIVATE OVOID_EXE="$<TARGET_FILE:ovoid>"
                                                     OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(bench_cli_tests ovoid ovoid_bench_study)
  ovoid_test(bench_tests bench/peers_test.cpp)
  target_link_libraries(bench_tests PRIVATE ovoid_bench_support)
endif()
# --- end bench cli tests ---

# The renderer: golden images (tests/golden/, regenerate with OVOID_UPDATE_GOLDEN=1, see
# tests/render/golden.h) and properties of what is drawn, on both context providers.
ovoid_test(render_tests render/renderer_test.cpp render/image_test.cpp
  render/shared_library_test.cpp render/text_test.cpp)
target_link_libraries(render_tests PRIVATE ovoid_render)
target_compile_definitions(render_tests PRIVATE OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")

# The body model and the pair rules (issue 13).
ovoid_test(body_tests anim/body_model_test.cpp)
target_link_libraries(body_tests PRIVATE ovoid_anim)
target_compile_definitions(body_tests PRIVATE OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
# --- skin (issue 12): the skin layer on analytic shapes, and on the shared characters ---
ovoid_test(skin_tests anim/skin_test.cpp anim/skin_data_test.cpp anim/skin_asset_test.cpp
           anim/skin_sweep_test.cpp)
target_link_libraries(skin_tests PRIVATE ovoid_testkit_skin ovoid_skin ovoid_anim PkgConfig::GMPXX)
target_compile_definitions(skin_tests PRIVATE OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
# --- end skin ---

# The review page (`ovoid check --html`) in a real browser: headless Chromium (Debian chromium,
# scripts/setup.sh); skipped (77) with a message where it is not installed.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME "browser: the report page loads, its rows are the JSON's pairs, its images load"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_page_test.py
                   $<TARGET_FILE:ovoid> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/browser)
  set_tests_properties("browser: the report page loads, its rows are the JSON's pairs, its images load"
                       PROPERTIES SKIP_RETURN_CODE 77 LABELS "browser" TIMEOUT 300
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()

# --- regression workflows (issue 18): render --compare, diff / check --baseline, JUnit XML ---
find_package(EXPAT REQUIRED)
ovoid_test(regress_tests cli/junit_test.cpp anim/report_diff_test.cpp cli/regress_cli_test.cpp)
target_link_libraries(regress_tests PRIVATE ovoid_cli ovoid_anim ovoid_render EXPAT::EXPAT
                                            nlohmann_json::nlohmann_json)
target_compile_definitions(regress_tests PRIVATE OVOID_EXE="$<TARGET_FILE:ovoid>"
                                                 OVOID_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(regress_tests ovoid)
# --- end regression workflows ---

# --- sweep (issue 14): certified checking between frames, analytic and against dense sampling ---
ovoid_test(sweep_tests anim/sweep_test.cpp anim/sweep_data_test.cpp)
target_link_libraries(sweep_tests PRIVATE ovoid_anim)
# --- end sweep ---
