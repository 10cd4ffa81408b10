# The command line's own parts (src/cli/): direction parsing, huge pages,
# exit codes.
demold_add_test(test_cli_parts
  SOURCES test_parse_direction.cpp test_heap_pages.cpp test_exit_codes.cpp
  LIBS demold_cli
  INCLUDES ${PROJECT_SOURCE_DIR}/src/cli)

# The demold executable end to end on the parts datasets/ makes and on
# ../shared when present.
demold_add_test(test_cli CLI
  SOURCES test_cli.cpp
  LIBS demold_pipeline nlohmann_json::nlohmann_json)
