# Components, dependencies pointing one way: core <- kernels, analysis, io, nbody <- sph, gravity
# <- sim <- compare (with render/maps, and render/vtk when built) <- app.
orbita_component(core DEPS Eigen3::Eigen fmt::fmt toml11::toml11)
orbita_component(io DEPS orbita::core PRIVATE_DEPS hdf5::hdf5)
orbita_component(nbody DEPS orbita::core OpenMP::OpenMP_CXX)
orbita_component(kernels DEPS orbita::core)
orbita_component(analysis DEPS orbita::core)
orbita_component(sph DEPS orbita::core orbita::kernels OpenMP::OpenMP_CXX)
orbita_component(gravity DEPS orbita::core orbita::kernels OpenMP::OpenMP_CXX)
orbita_component(galaxy DEPS orbita::sph orbita::gravity)
# orbita::parallel: the ranks of `orbita run` (world.hpp), MPI's or one; built by hand because
# exactly one of its two back ends is compiled.
if(ORBITA_WITH_MPI)
  file(GLOB parallel_backend CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallel/mpi/*.cpp)
else()
  file(GLOB parallel_backend CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallel/serial/*.cpp)
endif()
add_library(orbita_parallel STATIC ${CMAKE_CURRENT_SOURCE_DIR}/parallel/launcher.cpp
                                   ${parallel_backend})
target_include_directories(orbita_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/parallel/include)
target_link_libraries(orbita_parallel PUBLIC orbita::core)
if(ORBITA_WITH_MPI)
  target_link_libraries(orbita_parallel PRIVATE MPI::MPI_CXX)
endif()
orbita_compile_options(orbita_parallel)
add_library(orbita::parallel ALIAS orbita_parallel)
orbita_component(sim DEPS orbita::io orbita::nbody orbita::sph orbita::gravity orbita::galaxy)
# `orbita compare`: runs variants of a scene and writes one report. Its pictures need orbita::render
# (plots.cpp draws none without it); render/ is added after src/, the names resolve at generation.
orbita_component(compare DEPS orbita::sim orbita::analysis orbita::maps)
if(ORBITA_WITH_RENDER)
  target_link_libraries(orbita_compare PRIVATE orbita::render)
  target_compile_definitions(orbita_compare PRIVATE ORBITA_HAVE_RENDER=1)
endif()
