# Tests of src/: classification on procedural parts (no OCCT), reports, and
# the CLI end to end on the parts datasets/ makes and on ../shared when
# present.
add_executable(test_core
  synthetic_part.cpp
  test_classify_accessibility.cpp
  test_features_real_parts.cpp
  test_gltf.cpp
  test_heap_pages.cpp
  test_inaccessible_type.cpp
  test_parse_direction.cpp
  test_ray_origin.cpp
  test_real_parts.cpp
  test_report.cpp)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(test_core PRIVATE demold_core nlohmann_json::nlohmann_json
                                        GTest::gtest_main)
target_compile_options(test_core PRIVATE ${DEMOLD_WARNINGS})
target_compile_definitions(test_core PRIVATE DEMOLD_SHARED_DIR="${DEMOLD_SHARED_DIR}")
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)

add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE demold_core nlohmann_json::nlohmann_json
                                       GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE
  DEMOLD_EXE="$<TARGET_FILE:demold>"
  DEMOLD_DATASETS_EXE="$<TARGET_FILE:demold-datasets>"
  DEMOLD_SHARED_DIR="${DEMOLD_SHARED_DIR}")
add_dependencies(test_cli demold demold-datasets)
target_compile_options(test_cli PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)

add_executable(test_screen test_screen.cpp)
target_link_libraries(test_screen PRIVATE SQLite::SQLite3 GTest::gtest_main)
target_compile_definitions(test_screen PRIVATE
  DEMOLD_EXE="$<TARGET_FILE:demold>"
  DEMOLD_DATASETS_EXE="$<TARGET_FILE:demold-datasets>"
  DEMOLD_SHARED_DIR="${DEMOLD_SHARED_DIR}")
add_dependencies(test_screen demold demold-datasets)
target_compile_options(test_screen PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_screen DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# A real one-node Slurm on localhost runs an array job of `demold screen`
# and a merge job; skipped (exit 77) where Slurm cannot start.
add_test(NAME slurm_array_screen
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/slurm/test-slurm.sh
                 $<TARGET_FILE:demold> $<TARGET_FILE:demold-datasets>)
set_tests_properties(slurm_array_screen PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 600 RUN_SERIAL TRUE)

# Pictures, glTF and the HTML report end to end (a headless Chromium check
# runs when /usr/bin/chromium is installed).
add_executable(test_visual_cli test_visual_cli.cpp)
target_link_libraries(test_visual_cli PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_visual_cli PRIVATE
  DEMOLD_EXE="$<TARGET_FILE:demold>"
  DEMOLD_DATASETS_EXE="$<TARGET_FILE:demold-datasets>")
add_dependencies(test_visual_cli demold demold-datasets)
target_compile_options(test_visual_cli PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_visual_cli DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
