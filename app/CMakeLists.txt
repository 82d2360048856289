# The `ovoid` command. Its subcommands live in a library so that tests and fuzz targets can call
# the readers directly; main.cpp only dispatches.
add_library(ovoid_cli STATIC
  assets.cpp
  bench_cmd.cpp
  classify_cmd.cpp
  demo_cmd.cpp
  check_batch.cpp
  check_cmd.cpp
  rig_cmd.cpp
  fit_cmd.cpp
  render_options.cpp
  render_pair.cpp
  render_cmd.cpp
  render_compare.cpp
  diff_cmd.cpp
  figures_cmd.cpp
  figures_mesh.cpp
)
target_link_libraries(ovoid_cli PUBLIC ovoid_io ovoid_core ovoid_anim ovoid_render ovoid_view PRIVATE ovoid_warnings)
target_compile_definitions(ovoid_cli PRIVATE OVOID_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
find_package(Threads REQUIRED)
target_link_libraries(ovoid_cli PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
# The generated head (assets/meshes) stands in for the shared skull in `ovoid figures`.
target_link_libraries(ovoid_cli PRIVATE ovoid_assets_meshes)

add_executable(ovoid main.cpp)
target_compile_definitions(ovoid PRIVATE OVOID_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(ovoid PRIVATE ovoid_cli ovoid_warnings)
