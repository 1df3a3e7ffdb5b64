# orbita::test_support: header-only helpers shared by the tests and the benchmarks (sample
# generators), included as "orbita/test_support/x.hpp". Nothing in src/ or render/ links it.
add_library(orbita_test_support INTERFACE)
target_include_directories(orbita_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orbita_test_support INTERFACE orbita::gravity)
add_library(orbita::test_support ALIAS orbita_test_support)
