# Helpers that keep each component's CMakeLists.txt to a few lines.

# Common warnings and optimisation flags for every Orbita target. With ORBITA_SANITIZE (the
# `sanitize` preset) the code is instrumented with those sanitizers; a test or benchmark DRIVER
# is only linked with their runtimes: the code under test (every library, header-only code
# instantiated in them, the orbita executable) is instrumented, the test files are not, which
# halves the sanitizer build (a test file compiles in ~3 s instead of ~11 s).
function(orbita_compile_options target)
  cmake_parse_arguments(ARG "DRIVER" "" "" ${ARGN})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  if(ORBITA_SANITIZE)
    if(NOT ARG_DRIVER)
      target_compile_options(${target} PRIVATE -fsanitize=${ORBITA_SANITIZE}
                             -fno-sanitize-recover=all -fno-omit-frame-pointer)
    endif()
    target_link_options(${target} PUBLIC -fsanitize=${ORBITA_SANITIZE})
  endif()
  if(ORBITA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # No code reads errno after maths calls; without this flag GCC cannot vectorise std::sqrt.
  target_compile_options(${target} PRIVATE -fno-math-errno)
  if(ORBITA_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()

# orbita_component(NAME DEPS dep... PRIVATE_DEPS dep...) : library orbita_NAME from src/NAME/*.cpp.
# Public headers live in src/NAME/include/orbita/NAME/ and are included as "orbita/NAME/x.hpp".
# Private headers live beside the sources and are included by their path from the component root,
# e.g. "common/parallel.hpp" for src/nbody/common/parallel.hpp, whatever folder includes them.
# PRIVATE_DEPS are needed by the sources and private headers only (e.g. HDF5 for io): a static
# library still links them into its users, but their headers stay out of the users' include path.
# Header-only components (no .cpp yet) become INTERFACE libraries.
# orbita::NAME_internal (INTERFACE) adds the private headers and PRIVATE_DEPS to orbita::NAME, for
# the tests and benchmarks that check or time internals; nothing in src/ links it.
function(orbita_component name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  set(root ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${root}/*.cpp)
  if(sources)
    add_library(orbita_${name} STATIC ${sources})
    target_include_directories(orbita_${name} PUBLIC ${root}/include PRIVATE ${root})
    target_link_libraries(orbita_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    orbita_compile_options(orbita_${name})
    # ORBITA_UNITY (the `sanitize` preset, and CI's test build): the libraries then compile in
    # ~60 % of the CPU time (the headers of Eigen, toml11 and HDF5 parsed once per batch, not per
    # file), so a source's file-local names must not clash with another's of the same library.
    # GCC's -Wsubobject-linkage is meant for headers: in a batch every source is an included
    # file, and a class of a source holding a member of that source's anonymous namespace (a
    # pimpl's Impl) would warn where the plain build does not.
    if(ORBITA_UNITY)
      set_target_properties(orbita_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
      target_compile_options(orbita_${name} PRIVATE -Wno-subobject-linkage)
    endif()
  else()
    add_library(orbita_${name} INTERFACE)
    target_include_directories(orbita_${name} INTERFACE ${root}/include)
    target_link_libraries(orbita_${name} INTERFACE ${ARG_DEPS} ${ARG_PRIVATE_DEPS})
  endif()
  add_library(orbita::${name} ALIAS orbita_${name})

  add_library(orbita_${name}_internal INTERFACE)
  target_include_directories(orbita_${name}_internal INTERFACE ${root})
  target_link_libraries(orbita_${name}_internal INTERFACE orbita::${name} ${ARG_PRIVATE_DEPS})
  add_library(orbita::${name}_internal ALIAS orbita_${name}_internal)
endfunction()

# orbita_test_suite(NAME DEPS dep...) : one GoogleTest executable test_NAME from tests/NAME/*.cpp.
function(orbita_test_suite name)
  cmake_parse_arguments(ARG "" "" "DEPS;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE
    ORBITA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ORBITA_BINARY_DIR="${PROJECT_BINARY_DIR}"
    ORBITA_EXE="$<TARGET_FILE:orbita>")
  orbita_compile_options(test_${name} DRIVER)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${name};${ARG_LABELS}" ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
endfunction()

# orbita_test_pch(OWNER REUSED_BY suite...) : the headers every test file parses (GoogleTest,
# Eigen, the common standard headers) precompiled once, in test_OWNER, and reused by the other
# suites named, which must be compiled with the same flags (all of them with OpenMP): a test file
# then compiles in about half the time. The small suites without OpenMP (core, analysis, io) parse
# the headers themselves: a precompiled header of their own would cost more than it saves.
function(orbita_test_pch owner)
  cmake_parse_arguments(ARG "" "" "REUSED_BY" ${ARGN})
  if(NOT ORBITA_PCH OR NOT TARGET test_${owner})
    return()
  endif()
  target_precompile_headers(test_${owner} PRIVATE
    <gtest/gtest.h> <Eigen/Dense> <algorithm> <cmath> <functional> <map> <memory> <string>
    <vector>)
  foreach(suite IN LISTS ARG_REUSED_BY)
    if(TARGET test_${suite})
      target_precompile_headers(test_${suite} REUSE_FROM test_${owner})
    endif()
  endforeach()
endfunction()
