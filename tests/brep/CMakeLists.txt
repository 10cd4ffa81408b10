# Tests of the brep layer: procedural solids written to STEP/IGES/BREP files,
# bad files, and the real parts of ${DEMOLD_SHARED_DIR}/datasets/real.
add_executable(test_brep
  test_errors.cpp
  test_graph.cpp
  test_load.cpp
  test_real_parts.cpp
  test_samples.cpp
  test_shapes.cpp)
target_link_libraries(test_brep PRIVATE demold_brep_internals GTest::gtest_main)
target_compile_options(test_brep PRIVATE ${DEMOLD_WARNINGS})
target_compile_definitions(test_brep
  PRIVATE DEMOLD_SHARED_DIR="${DEMOLD_SHARED_DIR}")
gtest_discover_tests(test_brep DISCOVERY_TIMEOUT 60)

# The exact path (brep/exact_*.cpp, silhouette_split.cpp, and the
# src/common/projected_faces.cpp its pruning uses)
# on the labelled parts of datasets/ and on procedural shapes.
demold_add_test(test_exact
  SOURCES test_exact.cpp test_silhouette.cpp test_projected_faces.cpp
          test_perpendicular.cpp
  LIBS demold_brep_internals demold_common demold_datasets
  INCLUDES ${PROJECT_SOURCE_DIR}/tests/datasets)

# The independent reference (brep/reference_*.cpp, `demold reference`):
# procedural OCCT solids whose answers follow from their geometry.
demold_add_test(test_reference CLI TIMEOUT 300
  SOURCES test_reference_lines.cpp test_reference_samples.cpp
          test_reference_cli.cpp reference_shapes.cpp
  LIBS demold_brep_internals demold_report nlohmann_json::nlohmann_json)
