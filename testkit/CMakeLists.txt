# The one generator of labelled pair sets and the exact oracle that labels them, shared by the
# tests, the benchmarks and the fuzz targets. Not installed.
add_library(ovoid_testkit STATIC oracle.cpp pairsets.cpp)
target_link_libraries(ovoid_testkit PUBLIC ovoid_core PRIVATE ovoid_warnings)
