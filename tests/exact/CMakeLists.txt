# Tests of the exact path (brep/exact_*.cpp, silhouette_split.cpp), the
# hybrid mode and compare (src/hybrid.cpp, src/compare.cpp) on the labelled
# parts of datasets/ and on procedural shapes.
# names.cpp directly: demold_core is not needed for the exact path itself.
add_executable(test_exact test_exact.cpp test_silhouette.cpp test_projected_faces.cpp
               test_perpendicular.cpp ${PROJECT_SOURCE_DIR}/src/names.cpp)
target_include_directories(test_exact SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_include_directories(test_exact PRIVATE ${PROJECT_SOURCE_DIR}/tests/datasets
                           ${PROJECT_SOURCE_DIR}/datasets)
target_link_libraries(test_exact PRIVATE demold_brep demold_datasets
                      GTest::gtest_main ${DEMOLD_OCCT_LIBS})
target_compile_definitions(test_exact PRIVATE DEMOLD_SHARED_DIR="${DEMOLD_SHARED_DIR}")
target_compile_options(test_exact PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_exact DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The hybrid mode and compare on the labelled parts, a shadow thinner than
# the ray sampling, and the CLI's --mode and compare.
add_executable(test_hybrid test_hybrid.cpp test_exact_worker.cpp test_exact_lines.cpp
               test_wire_strip.cpp)
target_include_directories(test_hybrid SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(test_hybrid PRIVATE demold_core demold_datasets
                      nlohmann_json::nlohmann_json GTest::gtest_main
                      ${DEMOLD_OCCT_LIBS})
target_compile_definitions(test_hybrid PRIVATE
  DEMOLD_SHARED_DIR="${DEMOLD_SHARED_DIR}"
  DEMOLD_EXE="$<TARGET_FILE:demold>"
  DEMOLD_DATASETS_EXE="$<TARGET_FILE:demold-datasets>")
add_dependencies(test_hybrid demold demold-datasets)
target_compile_options(test_hybrid PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_hybrid DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The local-depth parts (datasets/parts_local_depth.cpp) in fast, exact and
# hybrid mode, and hybrid's overrule of the sweeps by lines.
add_executable(test_local_depth test_local_depth.cpp test_sweep_overrule.cpp)
target_include_directories(test_local_depth PRIVATE ${PROJECT_SOURCE_DIR}/tests/datasets
                           ${PROJECT_SOURCE_DIR}/datasets)
target_link_libraries(test_local_depth PRIVATE demold_core demold_datasets
                      GTest::gtest_main)
target_compile_options(test_local_depth PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_local_depth DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
