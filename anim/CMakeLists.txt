# Skeletons, clips, rigs, scenes and the frame loop (issue 5), and mesh import for fitting (issue 4).
find_package(CGAL 5.5 REQUIRED)
add_library(ovoid_anim STATIC
  skin.cpp
  skin_bound.cpp
  skin_tree.cpp
  skin_check.cpp
  skin_stage.cpp
  skin_sweep.cpp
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
  motion_bound.cpp
  sweep.cpp
  sweep_merge.cpp
  tolerance.cpp
  check.cpp
  fork_join.cpp
  report.cpp
  report_diff.cpp
  report_diff_output.cpp
  mesh_import.cpp
  mesh_validate.cpp
  gltf_validate.cpp
  bvh.cpp
  obj_mesh.cpp
  ply_off_mesh.cpp
)
add_library(ovoid::anim ALIAS ovoid_anim)
target_include_directories(ovoid_anim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
find_package(Threads REQUIRED)
target_link_libraries(ovoid_anim PUBLIC ovoid_core nlohmann_json::nlohmann_json Threads::Threads
                                 PRIVATE assimp::assimp $<BUILD_INTERFACE:ovoid_warnings>)

# The skin layer (skin*.cpp: skinning, regions, certified region bounds, trees, exact triangle
# tests) is part of the frame loop. CGAL (header-only, Debian's libcgal-dev 5.5) gives the exact
# predicates; it is linked privately, so only anim's own sources see it.
target_link_libraries(ovoid_anim PRIVATE CGAL::CGAL)
add_library(ovoid_skin INTERFACE)
target_link_libraries(ovoid_skin INTERFACE ovoid_anim)
add_library(ovoid::skin ALIAS ovoid_skin)
