# Tests of src/: classification on procedural parts (no OCCT), reports, and
# the CLI end to end on the parts datasets/ makes and on ../shared when
# present.
add_executable(test_core
  synthetic_part.cpp
  test_classify_accessibility.cpp
  test_features_real_parts.cpp
  test_parse_direction.cpp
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
