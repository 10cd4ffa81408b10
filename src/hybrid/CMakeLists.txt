# hybrid/: the exact path applied to the faces the rays leave in doubt: exact
# checks in worker processes, exact lines, and the sweeps overruled by lines.
add_library(demold_hybrid STATIC exact_worker.cpp hybrid.cpp sweep_overrule.cpp)
add_library(demold::hybrid ALIAS demold_hybrid)
target_link_libraries(demold_hybrid PUBLIC demold_common demold_classify demold_brep)
target_compile_options(demold_hybrid PRIVATE ${DEMOLD_WARNINGS})
