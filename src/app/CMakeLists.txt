# orbita::cli: the subcommands and the one place exceptions become exit codes; the executable is
# a two-line main over it, and in-process drivers (tests/fuzz) link the same library.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orbita_cli STATIC ${app_sources})
add_library(orbita::cli ALIAS orbita_cli)
target_include_directories(orbita_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orbita_cli PUBLIC orbita::sim PRIVATE orbita::compare orbita::parallel CLI11::CLI11)
if(ORBITA_WITH_RENDER)
  target_link_libraries(orbita_cli PRIVATE orbita::render)
  target_compile_definitions(orbita_cli PRIVATE ORBITA_HAVE_RENDER=1)
endif()
target_compile_definitions(orbita_cli PRIVATE ORBITA_VERSION="${PROJECT_VERSION}")
orbita_compile_options(orbita_cli)

add_executable(orbita main/main.cpp)
target_link_libraries(orbita PRIVATE orbita::cli)
orbita_compile_options(orbita)
set_target_properties(orbita PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
