# screen/: catalogues: the manifest, worker processes, the results database
# (SQLite), thumbnails and the HTML report.
add_library(demold_screen STATIC
  catalogue.cpp
  html_report.cpp
  results_db.cpp
  screen.cpp
  screen_tools.cpp
  screening_report.cpp
  sqlite_db.cpp)
add_library(demold::screen ALIAS demold_screen)
target_include_directories(demold_screen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demold_screen PUBLIC demold_report
                                    PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_options(demold_screen PRIVATE ${DEMOLD_WARNINGS})
# The HTML report's 3D view copies three.js (Debian's libjs-three) from here.
find_path(DEMOLD_THREE_JS_DIR build/three.min.js PATHS /usr/share/javascript/three)
if(NOT DEMOLD_THREE_JS_DIR)
  set(DEMOLD_THREE_JS_DIR "")
endif()
target_compile_definitions(demold_screen PRIVATE DEMOLD_THREE_JS_DIR="${DEMOLD_THREE_JS_DIR}")
