# The hybrid mode (src/hybrid/): exact checks in workers, exact lines, a
# shadow thinner than the ray sampling, compare, and the CLI's --mode.
demold_add_test(test_hybrid CLI
  SOURCES test_hybrid.cpp test_exact_worker.cpp test_exact_lines.cpp
          test_wire_strip.cpp test_one_band.cpp
  LIBS demold_brep_internals demold_pipeline demold_datasets
       nlohmann_json::nlohmann_json)

# The local-depth parts (datasets/parts_local_depth.cpp) in fast, exact and
# hybrid mode, and hybrid's overrule of the sweeps by lines.
demold_add_test(test_local_depth
  SOURCES test_local_depth.cpp test_sweep_overrule.cpp
  LIBS demold_brep_internals demold_pipeline demold_datasets
  INCLUDES ${PROJECT_SOURCE_DIR}/tests/datasets)
