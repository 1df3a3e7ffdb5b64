# orbita::maps: the numerics of rendering without VTK: SPH slices, column projections, 3D grids,
# periodic images, colour maps, profiles and the run scan that fixes a run's view. Built with or
# without ORBITA_WITH_RENDER; orbita::render (render/vtk) turns its maps into pictures and files.
file(GLOB_RECURSE maps_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orbita_maps STATIC ${maps_sources})
add_library(orbita::maps ALIAS orbita_maps)
target_include_directories(orbita_maps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(orbita_maps
  PUBLIC orbita::io orbita::kernels orbita::analysis orbita::core OpenMP::OpenMP_CXX)
orbita_compile_options(orbita_maps)
