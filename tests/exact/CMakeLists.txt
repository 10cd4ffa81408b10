# Tests of the exact path (brep/exact_*.cpp, silhouette_split.cpp), the
# hybrid mode and compare (src/hybrid.cpp, src/compare.cpp) on the labelled
# parts of datasets/ and on procedural shapes.
# names.cpp directly: demold_core is not needed for the exact path itself.
add_executable(test_exact test_exact.cpp test_silhouette.cpp
               ${PROJECT_SOURCE_DIR}/src/names.cpp)
target_include_directories(test_exact SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_include_directories(test_exact PRIVATE ${PROJECT_SOURCE_DIR}/tests/datasets)
target_link_libraries(test_exact PRIVATE demold_brep demold_datasets
                      GTest::gtest_main ${DEMOLD_OCCT_LIBS})
target_compile_options(test_exact PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_exact DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
