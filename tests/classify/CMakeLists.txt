# The ray classification (src/classify/) on procedural parts, no OCCT.
demold_add_test(test_classify
  SOURCES test_classify_accessibility.cpp test_inaccessible_type.cpp
          test_ray_origin.cpp
          test_ray_bundles.cpp test_ray_tallies.cpp test_doubtful_samples.cpp
  LIBS demold_classify demold_test_support
  INCLUDES ${PROJECT_SOURCE_DIR}/src/classify)
