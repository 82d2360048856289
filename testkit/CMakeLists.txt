# The one generator of labelled pair sets and the exact oracle that labels them, shared by the
# tests, the benchmarks and the fuzz targets. Not installed.
add_library(ovoid_testkit STATIC oracle.cpp pairsets.cpp)
target_link_libraries(ovoid_testkit PUBLIC ovoid_core PRIVATE ovoid_warnings)

# --- skin (issue 12): shapes and the brute-force skin answer (its own exact triangle test) ---
find_package(CGAL 5.5 REQUIRED)
add_library(ovoid_testkit_skin STATIC skin_shapes.cpp skin_brute_force.cpp)
target_include_directories(ovoid_testkit_skin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ovoid_testkit_skin PUBLIC ovoid_skin PRIVATE CGAL::CGAL ovoid_warnings)
# --- end skin ---
