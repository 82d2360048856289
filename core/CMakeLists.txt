add_library(ovoid_core STATIC
  error.cpp
  number_text.cpp
  ellipsoid.cpp
  characteristic.cpp
  roots.cpp
  exact.cpp
  prefilter.cpp
  classify.cpp
  classify_batch.cpp
  ellipsoid_columns.cpp
  contact.cpp
  broadphase.cpp
  fit_input.cpp
  hull.cpp
  enclose.cpp
  mvee.cpp
  fit.cpp
  polyhedron.cpp
)
add_library(ovoid::core ALIAS ovoid_core)
set_target_properties(ovoid_core PROPERTIES OUTPUT_NAME ovoid_core EXPORT_NAME core)
# Inside the tree headers include each other as "core/x.h"; installed, consumers write
# <ovoid/core/x.h>, so both <prefix>/include and <prefix>/include/ovoid are include directories.
target_include_directories(ovoid_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ovoid>)
target_link_libraries(ovoid_core PUBLIC Eigen3::Eigen PkgConfig::GMPXX PRIVATE PkgConfig::QHULL_R hwy::hwy $<BUILD_INTERFACE:ovoid_warnings>)
