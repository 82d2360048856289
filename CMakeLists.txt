cmake_minimum_required(VERSION 3.19)
project(ovoid VERSION 0.1.0 LANGUAGES CXX)

option(OVOID_BUILD_TESTS "Build the Catch2 tests" ON)
option(OVOID_BUILD_BENCH "Build the benchmarks (needs Google Benchmark, FCL, libccd)" ON)
option(OVOID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OVOID_BUILD_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)

# ccache when installed (scripts/setup.sh installs it): paths relative to the source tree, so
# clones in other folders share the cache.
find_program(OVOID_CCACHE ccache)
if(OVOID_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
                                  CCACHE_NOHASHDIR=1 ${OVOID_CCACHE})
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Error bounds in core/ assume every operation rounds once: no contraction into FMA, no fast-math.
# No -march=native: the installed library's Eigen alignment ABI must match its consumers'.
add_library(ovoid_warnings INTERFACE)
target_compile_options(ovoid_warnings INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off)
if(OVOID_SANITIZE)
  target_compile_options(ovoid_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
  target_link_options(ovoid_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx gmp)
pkg_check_modules(QHULL_R REQUIRED IMPORTED_TARGET qhull_r)
# classify_batch's SIMD levels, dispatched at run time (core/classify_batch.h)
find_package(hwy 1.0 REQUIRED)
find_package(assimp 5.2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

include(GNUInstallDirs)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(anim)
add_subdirectory(view)
add_subdirectory(app)

if(OVOID_BUILD_TESTS OR OVOID_BUILD_BENCH OR OVOID_BUILD_FUZZ)
  add_subdirectory(testkit)
endif()
# Always: the generated head mesh there is `ovoid figures`' stand-in for the skull.
add_subdirectory(assets)
if(OVOID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OVOID_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(OVOID_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# The Python package (pybind11; skipped with a message where pybind11 is absent).
add_subdirectory(python)

# Installation: headers under <prefix>/include/ovoid/{core,...}, the library, and a package config.
include(CMakePackageConfigHelpers)
install(TARGETS ovoid_core EXPORT ovoidTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ovoid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ovoid/core FILES_MATCHING PATTERN "*.h")
install(EXPORT ovoidTargets NAMESPACE ovoid:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ovoid)
configure_package_config_file(cmake/ovoidConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ovoidConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ovoid)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ovoidConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ovoidConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ovoidConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ovoid)
