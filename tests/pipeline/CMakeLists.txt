# analyze_file (src/pipeline/) on the real parts of ../shared, when present.
demold_add_test(test_pipeline
  SOURCES test_real_parts.cpp
  LIBS demold_pipeline)
