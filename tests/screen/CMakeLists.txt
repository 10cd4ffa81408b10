# Screening (src/screen/) end to end through the CLI.
demold_add_test(test_screen CLI
  SOURCES test_screen.cpp
  LIBS SQLite::SQLite3)

# A real one-node Slurm on localhost runs an array job of `demold screen`
# and a merge job; skipped (exit 77) where Slurm cannot start.
add_test(NAME slurm_array_screen
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/slurm/test-slurm.sh
                 $<TARGET_FILE:demold> $<TARGET_FILE:demold-datasets>)
set_tests_properties(slurm_array_screen PROPERTIES SKIP_RETURN_CODE 77
                     TIMEOUT 600 RUN_SERIAL TRUE)
