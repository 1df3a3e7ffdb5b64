# One benchmark executable per component: bench/<name>/*.cpp -> bench_<name>. Each is a timed
# driver with its own main() that prints its figures (no benchmark framework).
function(orbita_bench name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(bench_${name} ${sources})
  target_link_libraries(bench_${name} PRIVATE ${ARG_DEPS})
  orbita_compile_options(bench_${name} DRIVER)
endfunction()
orbita_bench(nbody DEPS orbita::nbody_internal)
orbita_bench(sph DEPS orbita::sim)
orbita_bench(gravity DEPS orbita::gravity orbita::test_support)
orbita_bench(sim DEPS orbita::sim)
orbita_bench(galaxy DEPS orbita::gravity)
# The column, slice and grid maps: VTK-free, so built with or without ORBITA_WITH_RENDER.
orbita_bench(render DEPS orbita::maps)
# Cost per particle-step against N, drawn with the charts of orbita::render.
if(ORBITA_WITH_RENDER)
  orbita_bench(scaling DEPS orbita::sim orbita::render)
endif()
