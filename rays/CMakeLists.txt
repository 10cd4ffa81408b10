# rays/: everything that touches Embree (and, later, OpenMesh).
add_library(demold_rays STATIC ray_scene.cpp render.cpp)
target_include_directories(demold_rays PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(demold_rays PRIVATE embree TBB::tbb)
target_compile_options(demold_rays PRIVATE ${DEMOLD_WARNINGS})
