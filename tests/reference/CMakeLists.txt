# Tests of the independent reference (brep/reference_*.cpp,
# src/reference_report.cpp, `demold reference`): procedural OCCT solids whose
# answers follow from their geometry, and the real parts of
# ${DEMOLD_SHARED_DIR} when present.
add_executable(test_reference test_reference_lines.cpp
               test_reference_samples.cpp test_reference_cli.cpp
               reference_shapes.cpp)
target_include_directories(test_reference SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(test_reference PRIVATE demold_core nlohmann_json::nlohmann_json
                      GTest::gtest_main ${DEMOLD_OCCT_LIBS})
target_compile_definitions(test_reference PRIVATE
  DEMOLD_SHARED_DIR="${DEMOLD_SHARED_DIR}"
  DEMOLD_EXE="$<TARGET_FILE:demold>")
add_dependencies(test_reference demold)
target_compile_options(test_reference PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_reference DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
