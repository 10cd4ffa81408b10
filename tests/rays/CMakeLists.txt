add_executable(test_rays test_ray_scene.cpp test_render.cpp)
target_link_libraries(test_rays PRIVATE demold_rays GTest::gtest_main)
target_compile_options(test_rays PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_rays DISCOVERY_TIMEOUT 60)
