# fuzz_cli: the scene and damaged-snapshot corpora through orbita::cli in forked children
# (issue 14). A test driver: under ORBITA_SANITIZE it is only linked with the sanitizer runtimes,
# while orbita::cli and the libraries under it are instrumented.
add_executable(fuzz_cli fuzz_main.cpp corpora.cpp runner.cpp scene_corpus.cpp snapshot_corpus.cpp
                        h5_edit.cpp)
target_link_libraries(fuzz_cli PRIVATE orbita::cli orbita::test_support hdf5::hdf5)
target_compile_definitions(fuzz_cli PRIVATE
  ORBITA_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ORBITA_FUZZ_EXE="$<TARGET_FILE:orbita>")
if(ORBITA_WITH_RENDER)
  target_compile_definitions(fuzz_cli PRIVATE ORBITA_FUZZ_HAVE_RENDER=1)
endif()
if(ORBITA_SANITIZE MATCHES "address")
  target_compile_definitions(fuzz_cli PRIVATE ORBITA_FUZZ_ASAN=1)
endif()
orbita_compile_options(fuzz_cli DRIVER)
# Its ctest entries are in tests/CMakeLists.txt, beside the sanitizer set that labels them.
