# Generators of the shipped assets (run by hand; their outputs are committed beside them).
add_executable(make_demo_pairs pairs/make_demo_pairs.cpp)
target_link_libraries(make_demo_pairs PRIVATE ovoid_testkit ovoid_cli ovoid_warnings)
add_executable(make_demo_clips clips/make_demo_clips.cpp)
target_link_libraries(make_demo_clips PRIVATE Eigen3::Eigen ovoid_warnings)
