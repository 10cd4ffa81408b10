# Feature recognition (src/features/) on the real parts of ../shared, when
# present, checked by invariants.
demold_add_test(test_features
  SOURCES test_features_real_parts.cpp
  LIBS demold_pipeline)
