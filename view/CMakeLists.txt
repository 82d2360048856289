# ovoid_view: the frames of a checked clip as render scenes (anim answers → render::Scene), shared
# by the `ovoid render` command and the render benchmark. Depends on anim/ and render/, never app/.
add_library(ovoid_view STATIC clip_view.cpp report_page.cpp)
target_include_directories(ovoid_view PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ovoid_view PUBLIC ovoid_anim ovoid_render PRIVATE ovoid_warnings)
