# Tests of the labelled parts, with a brute-force ray oracle (oracle.cpp)
# that re-derives every expectation from the geometry.
add_executable(test_datasets test_datasets.cpp oracle.cpp)
target_include_directories(test_datasets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_datasets PRIVATE demold_datasets GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_options(test_datasets PRIVATE ${DEMOLD_WARNINGS})
# Listing the tests builds no part, but keep a generous timeout anyway.
gtest_discover_tests(test_datasets DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600)

# The pipeline checked against these labels (test_labelled_classes.cpp,
# written by src/'s owners) needs demold_pipeline, which a datasets-only build
# does not have.
if(TARGET demold_pipeline AND EXISTS
   ${CMAKE_CURRENT_SOURCE_DIR}/test_labelled_classes.cpp)
  add_executable(test_labelled_classes test_labelled_classes.cpp)
  target_link_libraries(test_labelled_classes PRIVATE demold_pipeline demold_brep_internals
                        demold_datasets GTest::gtest_main)
  target_compile_options(test_labelled_classes PRIVATE ${DEMOLD_WARNINGS})
  gtest_discover_tests(test_labelled_classes DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
  # Metamorphic tests: rotation, scale, translation keep every class.
  add_executable(test_metamorphic test_metamorphic.cpp)
  target_include_directories(test_metamorphic SYSTEM PRIVATE
                             ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(test_metamorphic PRIVATE demold_pipeline demold_brep_internals demold_datasets
                        GTest::gtest_main)
  target_compile_options(test_metamorphic PRIVATE ${DEMOLD_WARNINGS})
  gtest_discover_tests(test_metamorphic DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
  # Mold feature recognition on the feature parts (parts_features.cpp).
  add_executable(test_labelled_features test_labelled_features.cpp)
  target_link_libraries(test_labelled_features PRIVATE demold_pipeline demold_brep_internals
                        demold_datasets GTest::gtest_main)
  target_compile_options(test_labelled_features PRIVATE ${DEMOLD_WARNINGS})
  gtest_discover_tests(test_labelled_features DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
  # Draft, side actions and parting lines on the mold parts (parts_mold.cpp).
  add_executable(test_mold_parts test_mold_parts.cpp)
  target_link_libraries(test_mold_parts PRIVATE demold_pipeline demold_brep_internals demold_datasets
                        GTest::gtest_main)
  target_compile_options(test_mold_parts PRIVATE ${DEMOLD_WARNINGS})
  gtest_discover_tests(test_mold_parts DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endif()
