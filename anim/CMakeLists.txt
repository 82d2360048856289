find_package(assimp REQUIRED)

add_library(ovoid_anim STATIC
  skeleton.cpp
  clip.cpp
  import.cpp
  rig.cpp
  scene.cpp
  step.cpp
  report.cpp
)
add_library(ovoid::anim ALIAS ovoid_anim)
target_link_libraries(ovoid_anim PUBLIC ovoid_core nlohmann_json::nlohmann_json
                                 PRIVATE assimp::assimp $<BUILD_INTERFACE:ovoid_warnings>)
