# orbita::render: the only target that sees VTK and OSMesa: frames, charts, profile plots, PNG and
# VTK XML files, movies and the `orbita render` orchestration, drawing the maps of orbita::maps.
# Public headers (include/) take particle views, io and maps types only; VTK and OSMesa stay
# PRIVATE so nothing else depends on them.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor IOXML IOImage InteractionStyle
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  RenderingContext2D RenderingContextOpenGL2 ChartsCore ViewsContext2D
  RenderingVolume RenderingVolumeOpenGL2)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

file(GLOB_RECURSE render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(orbita_render STATIC ${render_sources})
add_library(orbita::render ALIAS orbita_render)
target_include_directories(orbita_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# OSMesa is linked before VTK so that its GL entry points precede libOpenGL's (GLVND) in the
# executable's symbol lookup scope; see src/osmesa_context.cpp.
target_link_libraries(orbita_render
  PUBLIC orbita::maps orbita::io
  PRIVATE PkgConfig::OSMESA ${VTK_LIBRARIES})
# The executable must export our GLX stand-ins so libGLEW (loaded by VTK) binds to them.
target_link_options(orbita_render INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glXGetProcAddress"
  "LINKER:--export-dynamic-symbol=glXGetCurrentDisplay"
  "LINKER:--export-dynamic-symbol=glXQueryVersion"
  "LINKER:--export-dynamic-symbol=glXGetClientString")
orbita_compile_options(orbita_render)
vtk_module_autoinit(TARGETS orbita_render MODULES ${VTK_LIBRARIES})
