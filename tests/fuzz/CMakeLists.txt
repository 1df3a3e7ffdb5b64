# fuzz_cli: the scene and damaged-snapshot corpora through orbita::cli in forked children
# (issue 14). A test driver: under ORBITA_SANITIZE it is only linked with the sanitizer runtimes,
# while orbita::cli and the libraries under it are instrumented.
add_executable(fuzz_cli fuzz_main.cpp corpora.cpp runner.cpp scene_corpus.cpp snapshot_corpus.cpp
                        h5_edit.cpp)
target_link_libraries(fuzz_cli PRIVATE orbita::cli hdf5::hdf5)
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

# A huge allocation in the child must fail cleanly: RLIMIT_AS (4 GiB) in a plain build; under
# AddressSanitizer, whose shadow memory rules RLIMIT_AS out, the allocator's own bound.
set(fuzz_env "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive;DISPLAY="
    "ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=4096:detect_leaks=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
foreach(corpus IN ITEMS scenes snapshots)
  string(SUBSTRING ${corpus} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${corpus} 1 -1 rest)
  add_test(NAME Fuzz.${first}${rest} COMMAND fuzz_cli ${corpus})
  # Two children at a time: ctest -j2 gives the pair of cores to it alone.
  set_tests_properties(Fuzz.${first}${rest} PROPERTIES LABELS "fuzz" ENVIRONMENT "${fuzz_env}"
                       TIMEOUT 600 PROCESSORS 2)
endforeach()
