# --- mesh import (assimp) ---
add_library(ovoid_anim STATIC
  mesh_import.cpp
)
add_library(ovoid::anim ALIAS ovoid_anim)
target_include_directories(ovoid_anim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ovoid_anim PUBLIC ovoid_core PRIVATE assimp::assimp ovoid_warnings)
