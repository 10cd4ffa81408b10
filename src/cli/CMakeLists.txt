# cli/: the demold executable: option parsing, the supervised child process,
# and the one place where errors become exit codes. demold_cli holds all but
# main() so that tests can reach its parts.
add_library(demold_cli STATIC cli_checks.cpp cli_reference.cpp cli_render.cpp
                              cli_screen.cpp parse_direction.cpp supervisor.cpp)
add_library(demold::cli ALIAS demold_cli)
target_link_libraries(demold_cli PUBLIC demold_screen CLI11::CLI11)
target_compile_options(demold_cli PRIVATE ${DEMOLD_WARNINGS})

add_executable(demold main.cpp)
target_link_libraries(demold PRIVATE demold_cli)
target_compile_options(demold PRIVATE ${DEMOLD_WARNINGS})
install(TARGETS demold RUNTIME DESTINATION bin)
# build/src/demold, where the scripts and the README look for it.
set_target_properties(demold PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src)
