# One test binary per folder of the project. Tests that need ../shared skip
# cleanly when it is absent.
get_filename_component(DEMOLD_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

add_subdirectory(brep)
add_subdirectory(rays)
add_subdirectory(src)
add_subdirectory(datasets)
add_subdirectory(exact)
add_subdirectory(fuzz)
add_subdirectory(mesh)
add_subdirectory(reference)
