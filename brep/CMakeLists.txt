# demold_brep: reads STEP/IGES/BREP files with OpenCASCADE and turns every
# solid into plain PartData (tagged mesh, face samples, face graph). OCCT stays
# private: only the internal headers brep/prepare.hpp and brep/stages.hpp
# mention its types.
add_library(demold_brep STATIC
  face_data.cpp
  face_graph.cpp
  exact_cut.cpp
  exact_face.cpp
  local_depth.cpp
  exact_lines.cpp
  exact_naive.cpp
  exact_perpendicular.cpp
  exact_sweep.cpp
  face_samples.cpp
  heal.cpp
  load_part.cpp
  make_solids.cpp
  prepare_solid.cpp
  read_shape.cpp
  reference_lines.cpp
  reference_samples.cpp
  silhouette_contours.cpp
  silhouette_split.cpp
  solid_topology.cpp
  surface_area.cpp
  tessellate.cpp)
target_include_directories(demold_brep
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${PROJECT_SOURCE_DIR})
# SYSTEM: OCCT's own headers trip -Wdeprecated-declarations (std::iterator).
target_include_directories(demold_brep SYSTEM
  PRIVATE ${OpenCASCADE_INCLUDE_DIR})
# The faces' meshes seen along d (projected_faces.hpp) prune the sweeps.
target_link_libraries(demold_brep PUBLIC demold_common PRIVATE ${DEMOLD_OCCT_LIBS})
target_compile_options(demold_brep PRIVATE ${DEMOLD_WARNINGS})
target_compile_features(demold_brep PUBLIC cxx_std_17)

# For tests only: brep's internal headers ("brep/prepare.hpp", OCCT types)
# and the OCCT libraries they need.
add_library(demold_brep_internals INTERFACE)
target_include_directories(demold_brep_internals INTERFACE ${PROJECT_SOURCE_DIR})
target_include_directories(demold_brep_internals SYSTEM INTERFACE
                           ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(demold_brep_internals INTERFACE demold_brep ${DEMOLD_OCCT_LIBS})
