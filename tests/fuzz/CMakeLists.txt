# libFuzzer targets (clang only; scripts/fuzz.sh configures CXX=clang++-14 -DOVOID_BUILD_FUZZ=ON
# with CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined, so that the libraries carry
# coverage instrumentation and sanitizers too).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "OVOID_BUILD_FUZZ needs clang (libFuzzer): CXX=clang++-14")
endif()
function(ovoid_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${ARGN} ovoid_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()
ovoid_fuzz_target(fuzz_pairs_csv pairs_csv_fuzz.cpp ovoid_io)
ovoid_fuzz_target(fuzz_classify classify_fuzz.cpp ovoid_testkit ovoid_core)
ovoid_fuzz_target(fuzz_scene scene_fuzz.cpp ovoid_anim)
ovoid_fuzz_target(fuzz_bvh bvh_fuzz.cpp ovoid_anim)
