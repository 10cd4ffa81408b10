# classify/: accessibility along +-d by ray bundles (the paper's section 3),
# dual-face regions, the Eq. 2 type of inaccessible faces, and draft.
add_library(demold_classify STATIC
  classify_accessibility.cpp
  doubtful_samples.cpp
  draft.cpp
  inaccessible_type.cpp
  ray_bundles.cpp
  ray_origin.cpp
  ray_tallies.cpp
  region_classes.cpp
  split_regions.cpp
  summary.cpp)
add_library(demold::classify ALIAS demold_classify)
target_include_directories(demold_classify PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demold_classify PUBLIC demold_common demold_rays demold_brep
                                      PRIVATE Eigen3::Eigen TBB::tbb)
target_compile_options(demold_classify PRIVATE ${DEMOLD_WARNINGS})
