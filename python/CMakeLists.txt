# The `ovoid` Python package (DESIGN.md, "Python"): the pybind11 module _ovoid and the pure-Python
# files, assembled in <build>/python/ovoid so that `PYTHONPATH=build/python python3 -c "import
# ovoid"` works after the build, and installed into <prefix>/${OVOID_PYTHON_INSTALL_DIR}.
# Built only where pybind11 (Debian's pybind11-dev) and the Python headers are found.
# Debian's interpreter (python3-numpy and python3-distributed are installed for it), not whatever
# python3 comes first on PATH.
# Sanitizer builds: Debian's interpreter is not instrumented, and an ASan-linked extension cannot be
# loaded into it without preloading the runtime; the module's C++ (classify_batch, the report) is
# covered there by the C++ tests, the Python tests run in the Release build.
if(OVOID_SANITIZE)
  message(STATUS "ovoid: sanitizer build, the Python module and its tests are not built")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "ovoid: pybind11 or the Python 3 headers not found; the Python module is not built "
                 "(scripts/setup.sh installs pybind11-dev, python3-dev, python3-numpy)")
  return()
endif()

set(OVOID_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "where `cmake --install` puts the ovoid Python package, relative to the prefix")

pybind11_add_module(ovoid_python MODULE NO_EXTRAS ovoid_module.cpp)
set_target_properties(ovoid_python PROPERTIES OUTPUT_NAME _ovoid
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/ovoid)
target_link_libraries(ovoid_python PRIVATE ovoid_anim ovoid_core ovoid_warnings)

set(ovoid_python_files ovoid/__init__.py ovoid/batch.py)
foreach(f ${ovoid_python_files})
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/${f} COPYONLY)
endforeach()
install(TARGETS ovoid_python LIBRARY DESTINATION ${OVOID_PYTHON_INSTALL_DIR}/ovoid)
install(FILES ${ovoid_python_files} DESTINATION ${OVOID_PYTHON_INSTALL_DIR}/ovoid)

if(OVOID_BUILD_TESTS)
  # Debian's interpreter and numpy, the module from the build tree; each file is one test.
  foreach(t module check batch install)
    add_test(NAME "python: ${t}" COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${t}.py)
    set_tests_properties("python: ${t}" PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OVOID_EXE=$<TARGET_FILE:ovoid>;OVOID_SOURCE_DIR=${PROJECT_SOURCE_DIR};OVOID_PAIRS_CSV=${PROJECT_SOURCE_DIR}/assets/pairs/demo_pairs.csv;OVOID_BUILD_DIR=${PROJECT_BINARY_DIR};OVOID_PYTHON_INSTALL_DIR=${OVOID_PYTHON_INSTALL_DIR}"
      SKIP_RETURN_CODE 77)
  endforeach()
  set_tests_properties("python: batch" PROPERTIES TIMEOUT 120)
endif()
