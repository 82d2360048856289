# Skeletons, clips, rigs, scenes and the frame loop (issue 5), and mesh import for fitting (issue 4).
add_library(ovoid_anim STATIC
  skeleton.cpp
  body_model.cpp
  pair_policy.cpp
  clip.cpp
  import.cpp
  rig.cpp
  scene.cpp
  pose.cpp
  pair_filter.cpp
  narrow.cpp
  summary.cpp
  tolerance.cpp
  check.cpp
  report.cpp
  mesh_import.cpp
  mesh_validate.cpp
  bvh.cpp
  obj_mesh.cpp
)
add_library(ovoid::anim ALIAS ovoid_anim)
target_include_directories(ovoid_anim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ovoid_anim PUBLIC ovoid_core nlohmann_json::nlohmann_json
                                 PRIVATE assimp::assimp $<BUILD_INTERFACE:ovoid_warnings>)

# --- skin (issue 12): skinning, regions, certified region bounds, trees, exact triangle tests ---
# CGAL (header-only, Debian's libcgal-dev 5.5) for the exact predicates; only this library and
# what links it see CGAL.
find_package(CGAL 5.5 REQUIRED)
add_library(ovoid_skin STATIC skin.cpp skin_bound.cpp skin_tree.cpp skin_check.cpp)
add_library(ovoid::skin ALIAS ovoid_skin)
target_include_directories(ovoid_skin PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ovoid_skin PUBLIC ovoid_anim ovoid_core
                                 PRIVATE CGAL::CGAL assimp::assimp $<BUILD_INTERFACE:ovoid_warnings>)
# --- end skin ---
