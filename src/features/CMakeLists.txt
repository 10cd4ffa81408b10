# features/: protrusions, depressions, Type-I and Type-II intersections, their
# verified release directions, side actions and the parting line.
add_library(demold_features STATIC
  convex_hull_faces.cpp
  edge_loops.cpp
  features.cpp
  features_depressions.cpp
  features_groups.cpp
  features_protrusions.cpp
  features_type_ii.cpp
  parting_line.cpp
  release_direction.cpp
  side_actions.cpp)
add_library(demold::features ALIAS demold_features)
target_include_directories(demold_features PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demold_features PUBLIC demold_classify PRIVATE Eigen3::Eigen TBB::tbb)
target_compile_options(demold_features PRIVATE ${DEMOLD_WARNINGS})
