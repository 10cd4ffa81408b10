cmake_minimum_required(VERSION 3.22)
project(demold VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEMOLD_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DEMOLD_WERROR "Turn compiler warnings into errors (on in scripts/test.sh)" OFF)

# Every dependency is a Debian 12 package: scripts/install-deps.sh installs them.
# OCCT's version file accepts only exact versions: check the minor by hand.
# Debian's DataExchange targets reference the OCAF and visualization
# libraries, so those components (and their -dev packages) are needed for the
# config to load, though demold links none of them.
find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData
             ModelingAlgorithms Visualization ApplicationFramework DataExchange)
if(OpenCASCADE_VERSION VERSION_LESS 7.6)
  message(FATAL_ERROR "demold needs OpenCASCADE >= 7.6, found ${OpenCASCADE_VERSION}")
endif()
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(TinyGLTF REQUIRED)  # Debian libtinygltf-dev: the shared library
# Debian's libopenmesh-dev: the OpenMeshCore target (mesh inputs, issue 36).
find_package(OpenMesh REQUIRED CONFIG)

set(DEMOLD_WARNINGS -Wall -Wextra -Wpedantic)
if(DEMOLD_WERROR)
  list(APPEND DEMOLD_WARNINGS -Werror)
endif()

# The OCCT libraries demold links (brep/ and datasets/ only).
set(DEMOLD_OCCT_LIBS TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo
    TKTopAlgo TKPrim TKBO TKBool TKFillet TKOffset TKShHealing TKMesh TKXSBase
    TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKIGES)

add_subdirectory(brep)
add_subdirectory(rays)
add_subdirectory(mesh)
add_subdirectory(src)
add_subdirectory(datasets)

if(DEMOLD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

