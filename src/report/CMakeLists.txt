# report/: what a run gives a user: tables, JSON, pictures, glTF, tagged
# meshes and the reference's report.
add_library(demold_report STATIC
  gltf_export.cpp
  mesh_export.cpp
  reference_report.cpp
  report.cpp
  report_features.cpp
  visual.cpp)
add_library(demold::report ALIAS demold_report)
target_include_directories(demold_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demold_report PUBLIC demold_pipeline
                                    PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
target_compile_options(demold_report PRIVATE ${DEMOLD_WARNINGS})
