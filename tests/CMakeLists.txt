# One test binary per folder of the project. Tests that need ../shared skip
# cleanly when it is absent.
get_filename_component(DEMOLD_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

# demold_add_test(NAME SOURCES ... LIBS ... [INCLUDES ...] [CLI] [TIMEOUT s])
# One GoogleTest binary: tests/support/ on its include path, the paths of
# ../shared, the demold and demold-datasets executables as macros, and CLI to
# build those executables first (tests that run them).
function(demold_add_test name)
  cmake_parse_arguments(T "CLI" "TIMEOUT" "SOURCES;LIBS;INCLUDES" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
                                             ${T_INCLUDES})
  target_compile_options(${name} PRIVATE ${DEMOLD_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    DEMOLD_SHARED_DIR="${DEMOLD_SHARED_DIR}"
    DEMOLD_EXE="$<TARGET_FILE:demold>"
    DEMOLD_DATASETS_EXE="$<TARGET_FILE:demold-datasets>")
  if(T_CLI)
    add_dependencies(${name} demold demold-datasets)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${T_TIMEOUT})
endfunction()

# tests/support/: helpers shared by several folders (procedural parts, the
# lists of real parts in ../shared).
add_library(demold_test_support STATIC support/synthetic_part.cpp)
target_include_directories(demold_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(demold_test_support PUBLIC demold_common)
target_compile_options(demold_test_support PRIVATE ${DEMOLD_WARNINGS})

# One folder per folder of the project.
add_subdirectory(brep)
add_subdirectory(rays)
add_subdirectory(mesh)
add_subdirectory(classify)
add_subdirectory(hybrid)
add_subdirectory(features)
add_subdirectory(pipeline)
add_subdirectory(report)
add_subdirectory(screen)
add_subdirectory(cli)
add_subdirectory(datasets)
# The fuzz harness of the command line (demold-fuzz, scripts/fuzz.sh).
add_subdirectory(fuzz)
