# src/: classification, reports and the CLI, in plain C++ on the data types.
add_library(demold_core STATIC
  analyze.cpp
  auto_direction.cpp
  catalogue.cpp
  classify_accessibility.cpp
  ray_origin.cpp
  compare.cpp
  convex_hull_faces.cpp
  draft.cpp
  edge_loops.cpp
  features.cpp
  features_depressions.cpp
  features_groups.cpp
  features_protrusions.cpp
  features_type_ii.cpp
  exact_worker.cpp
  hybrid.cpp
  inaccessible_type.cpp
  mesh_export.cpp
  names.cpp
  parse_direction.cpp
  parting_line.cpp
  reference_report.cpp
  release_direction.cpp
  report.cpp
  report_features.cpp
  results_db.cpp
  screen.cpp
  screen_tools.cpp
  side_actions.cpp
  split_regions.cpp
  sweep_overrule.cpp
  visual.cpp
  html_report.cpp
  sqlite_db.cpp)
target_include_directories(demold_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demold_core PUBLIC demold_brep demold_rays demold_mesh
                                  PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen TBB::tbb
                                  SQLite::SQLite3)
target_compile_options(demold_core PRIVATE ${DEMOLD_WARNINGS})

add_executable(demold main.cpp cli_checks.cpp cli_reference.cpp cli_render.cpp
                      cli_screen.cpp
                      supervisor.cpp)
target_link_libraries(demold PRIVATE demold_core CLI11::CLI11)
target_compile_options(demold PRIVATE ${DEMOLD_WARNINGS})
install(TARGETS demold RUNTIME DESTINATION bin)
