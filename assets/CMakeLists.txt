# Generators of the shipped assets (run by hand; their outputs are committed beside them).
if(TARGET ovoid_testkit)
  add_executable(make_demo_pairs pairs/make_demo_pairs.cpp)
  target_link_libraries(make_demo_pairs PRIVATE ovoid_testkit ovoid_io ovoid_warnings)
endif()
add_executable(make_demo_clips clips/make_demo_clips.cpp)
target_link_libraries(make_demo_clips PRIVATE Eigen3::Eigen ovoid_warnings)

# --- generated meshes (issue 4): the head-like mesh of the fitting tests and benchmarks ---
add_library(ovoid_assets_meshes STATIC meshes/head_mesh.cpp)
target_include_directories(ovoid_assets_meshes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ovoid_assets_meshes PUBLIC ovoid_core PRIVATE ovoid_warnings)
add_executable(make_head meshes/make_head.cpp)
target_link_libraries(make_head PRIVATE ovoid_assets_meshes ovoid_warnings)

# --- the skinned demo character (issue 12): assets/skinned/demo_reach.glb and its expected results ---
add_executable(make_demo_reach skinned/make_demo_reach.cpp)
target_link_libraries(make_demo_reach PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json ovoid_warnings)
