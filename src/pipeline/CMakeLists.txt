# pipeline/: a part from file to report: analyze (read, classify, exact,
# features), compare fast with exact, and the automatic direction.
add_library(demold_pipeline STATIC analyze.cpp auto_direction.cpp compare.cpp)
add_library(demold::pipeline ALIAS demold_pipeline)
target_link_libraries(demold_pipeline PUBLIC demold_hybrid demold_features demold_mesh
                                      PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb)
target_compile_options(demold_pipeline PRIVATE ${DEMOLD_WARNINGS})
