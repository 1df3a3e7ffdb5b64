cmake_minimum_required(VERSION 3.25)
project(orbita VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Symplectic N-body, SPH with self-gravity, and SPH rendering")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ORBITA_WITH_RENDER "Build the VTK/OSMesa pictures, orbita::render (orbita::maps always)" ON)
option(ORBITA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ORBITA_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(ORBITA_NATIVE "Compile with -march=native" ON)
option(ORBITA_PCH "Precompile the headers of the test suites" ON)
set(ORBITA_SANITIZE "" CACHE STRING
    "Sanitizers to instrument the libraries and executables with, e.g. address,undefined")
option(ORBITA_UNITY "Compile each simulator library in batches of 8 sources (unity build)" OFF)
option(ORBITA_WERROR "Turn compiler warnings into errors (scripts/test.sh and CI set it)" OFF)
option(ORBITA_WITH_MPI "Run on several MPI ranks under mpirun (OpenMPI, when found)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(OrbitaTargets)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
set(HDF5_PREFER_PARALLEL FALSE)
find_package(HDF5 REQUIRED COMPONENTS C)
# MPI (Debian's libopenmpi-dev): only src/parallel sees it. The serial HDF5 stays the one HDF5 in
# the process; MPI adds no HDF5 of its own.
if(ORBITA_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(WARNING "MPI not found: orbita runs on one rank (install libopenmpi-dev)")
    set(ORBITA_WITH_MPI OFF)
  endif()
endif()

add_subdirectory(src)
# Rendering: the VTK-free maps always, the VTK/OSMesa pictures on request.
add_subdirectory(render/maps)
if(ORBITA_WITH_RENDER)
  add_subdirectory(render/vtk)
endif()
add_subdirectory(src/app)

# Header-only helpers shared by the tests and the benchmarks.
if(ORBITA_BUILD_TESTS OR ORBITA_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(ORBITA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(ORBITA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
