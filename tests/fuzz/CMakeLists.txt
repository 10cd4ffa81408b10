# Untrusted input: seeded mutants of STEP, IGES and BREP parts run through
# `demold analyze`. demold-fuzz is the benchmark (scripts/fuzz.sh); test_fuzz
# runs a fast subset and the supervisor's own cases.
find_package(Threads REQUIRED)
add_library(demold_fuzz_lib STATIC mutate.cpp run_demold.cpp)
target_link_libraries(demold_fuzz_lib PUBLIC nlohmann_json::nlohmann_json)
target_include_directories(demold_fuzz_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(demold_fuzz_lib PRIVATE ${DEMOLD_WARNINGS})

add_executable(demold-fuzz fuzz_main.cpp)
target_link_libraries(demold-fuzz PRIVATE demold_fuzz_lib Threads::Threads)
target_compile_options(demold-fuzz PRIVATE ${DEMOLD_WARNINGS})

add_executable(test_fuzz test_fuzz.cpp test_supervisor.cpp)
target_link_libraries(test_fuzz PRIVATE demold_fuzz_lib GTest::gtest_main)
target_compile_definitions(test_fuzz PRIVATE
  DEMOLD_EXE="$<TARGET_FILE:demold>"
  DEMOLD_DATASETS_EXE="$<TARGET_FILE:demold-datasets>")
add_dependencies(test_fuzz demold demold-datasets)
target_compile_options(test_fuzz PRIVATE ${DEMOLD_WARNINGS})
gtest_discover_tests(test_fuzz DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
