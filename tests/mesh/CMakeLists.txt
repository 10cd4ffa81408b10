# Mesh inputs (mesh/): reading, repairs, patches and fits with meshes written
# by OpenMesh (test_mesh_read.cpp, no OCCT), labelled parts as STL against
# their B-rep originals (test_mesh_parts.cpp), the command line and
# screening of a mesh-only catalogue (test_mesh_cli.cpp).
add_executable(test_mesh test_mesh_read.cpp test_mesh_parts.cpp)
target_link_libraries(test_mesh PRIVATE demold_pipeline demold_brep_internals demold_datasets
                      OpenMeshCore GTest::gtest_main)
target_compile_options(test_mesh PRIVATE ${DEMOLD_WARNINGS})
# GCC 12's false positive in OpenMesh's PropertyT<VectorT>::push_back (its
# new_allocator.h construct, "<anonymous> may be used uninitialized"), as in
# mesh/: only the translation units that build OpenMesh meshes.
set_source_files_properties(test_mesh_read.cpp test_mesh_cli.cpp PROPERTIES
                            COMPILE_OPTIONS -Wno-maybe-uninitialized)
gtest_discover_tests(test_mesh DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_executable(test_mesh_cli test_mesh_cli.cpp)
target_link_libraries(test_mesh_cli PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json
                      OpenMeshCore GTest::gtest_main)
target_compile_definitions(test_mesh_cli PRIVATE
  DEMOLD_EXE="$<TARGET_FILE:demold>"
  DEMOLD_DATASETS_EXE="$<TARGET_FILE:demold-datasets>")
add_dependencies(test_mesh_cli demold demold-datasets)
target_compile_options(test_mesh_cli PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_mesh_cli DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
