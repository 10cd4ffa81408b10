# Labelled test parts (OCCT) and the demold-datasets writer.
add_library(demold_datasets STATIC
  labelled_parts.cpp
  part_builders.cpp
  parts_basic.cpp
  parts_features.cpp
  parts_features_paper.cpp
  parts_mold.cpp
  parts_paper.cpp
  parts_undercuts.cpp
  parts_local_depth.cpp
  dataset_io.cpp
  sphere_pockets.cpp)
target_include_directories(demold_datasets PUBLIC
  ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/datasets)
# SYSTEM: OCCT's own headers are not -Wpedantic clean.
target_include_directories(demold_datasets SYSTEM PUBLIC
  ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(demold_datasets
  PUBLIC ${DEMOLD_OCCT_LIBS} TKSTL
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(demold_datasets PRIVATE ${DEMOLD_WARNINGS})

add_executable(demold-datasets make_datasets.cpp)
target_link_libraries(demold-datasets PRIVATE demold_datasets)
target_compile_options(demold-datasets PRIVATE ${DEMOLD_WARNINGS})
