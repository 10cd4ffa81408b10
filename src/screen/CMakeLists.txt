# screen/: catalogues: the manifest, worker processes, the results database
# (SQLite), thumbnails and the HTML report.
add_library(demold_screen STATIC
  catalogue.cpp
  html_report.cpp
  results_db.cpp
  screen.cpp
  screen_tools.cpp
  sqlite_db.cpp)
add_library(demold::screen ALIAS demold_screen)
target_include_directories(demold_screen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demold_screen PUBLIC demold_report
                                    PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_options(demold_screen PRIVATE ${DEMOLD_WARNINGS})
