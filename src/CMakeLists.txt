# src/: the pipeline in plain C++ on the data types of include/demold/, one
# library per stage, each depending only on the stages before it:
#   common <- classify <- hybrid, features <- pipeline <- report <- screen <- cli
# docs/architecture.md draws the pipeline and states each folder's role.
add_subdirectory(common)
add_subdirectory(classify)
add_subdirectory(hybrid)
add_subdirectory(features)
add_subdirectory(pipeline)
add_subdirectory(report)
add_subdirectory(screen)
add_subdirectory(cli)
