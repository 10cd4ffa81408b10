# common/: what every stage shares, brep/'s exact path included: the names of
# the classes and modes (the strings of the JSON edge), the faces' meshes seen
# along d (projected_faces.cpp), and small process helpers.
add_library(demold_common STATIC names.cpp projected_faces.cpp)
add_library(demold::common ALIAS demold_common)
target_include_directories(demold_common PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(demold_common PRIVATE ${DEMOLD_WARNINGS})
target_compile_features(demold_common PUBLIC cxx_std_17)
