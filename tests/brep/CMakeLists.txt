# Tests of the brep layer: procedural solids written to STEP/IGES/BREP files,
# bad files, and the real parts of ${DEMOLD_SHARED_DIR}/datasets/real.
add_executable(test_brep
  test_errors.cpp
  test_graph.cpp
  test_load.cpp
  test_real_parts.cpp
  test_samples.cpp
  test_shapes.cpp)
target_link_libraries(test_brep PRIVATE demold_brep GTest::gtest_main
                      ${DEMOLD_OCCT_LIBS})
target_include_directories(test_brep SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_options(test_brep PRIVATE ${DEMOLD_WARNINGS})
target_compile_definitions(test_brep
  PRIVATE DEMOLD_SHARED_DIR="${DEMOLD_SHARED_DIR}")
gtest_discover_tests(test_brep DISCOVERY_TIMEOUT 60)
