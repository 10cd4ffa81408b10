# demold_mesh: reads STL/OBJ/PLY/OFF with OpenMesh into plain PartData (smooth
# patches with fitted surfaces, samples, patch graph) and writes tagged
# meshes. OpenMesh only: no translation unit here sees OCCT.
add_library(demold_mesh STATIC
  load_mesh.cpp
  mesh_part.cpp
  patch_graph.cpp
  patches.cpp
  read_mesh.cpp
  surface_fit.cpp
  write_mesh.cpp)
target_include_directories(demold_mesh
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(demold_mesh PUBLIC OpenMeshCore PRIVATE Eigen3::Eigen)
# OpenMesh's PropertyT<Vec3d>::push_back trips -Wmaybe-uninitialized.
target_compile_options(demold_mesh PRIVATE ${DEMOLD_WARNINGS} -Wno-maybe-uninitialized)
target_compile_features(demold_mesh PUBLIC cxx_std_17)
