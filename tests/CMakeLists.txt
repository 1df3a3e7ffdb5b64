include(GoogleTest)
orbita_test_suite(core DEPS orbita::core)
orbita_test_suite(analysis DEPS orbita::analysis)
orbita_test_suite(io DEPS orbita::io_internal orbita::test_support)
orbita_test_suite(nbody DEPS orbita::nbody_internal orbita::analysis)
orbita_test_suite(sph DEPS orbita::sim orbita::sph_internal orbita::analysis)
orbita_test_suite(gravity DEPS orbita::gravity orbita::test_support)
orbita_test_suite(galaxy DEPS orbita::galaxy orbita::gravity)
orbita_test_suite(sim DEPS orbita::sim_internal orbita::test_support)
orbita_test_suite(cli DEPS orbita::sim orbita::test_support)
orbita_test_suite(maps DEPS orbita::maps orbita::test_support)
orbita_test_suite(compare DEPS orbita::compare orbita::sim orbita::analysis orbita::test_support)
if(ORBITA_WITH_RENDER)
  orbita_test_suite(render DEPS orbita::render orbita::sim orbita::test_support)
endif()
orbita_test_pch(sph REUSED_BY nbody gravity sim cli maps render compare)

# The CLI tests run the orbita executable as a user would.
if(TARGET test_cli)
  add_dependencies(test_cli orbita)
  if(ORBITA_WITH_RENDER)
    target_compile_definitions(test_cli PRIVATE ORBITA_HAVE_RENDER=1)
    target_link_libraries(test_cli PRIVATE orbita::render)
  endif()
endif()

# `orbita compare` runs the orbita executable too.
if(TARGET test_compare)
  add_dependencies(test_compare orbita)
  if(ORBITA_WITH_RENDER)
    target_compile_definitions(test_compare PRIVATE ORBITA_HAVE_RENDER=1)
  endif()
endif()

# The full Kepler-solver check: a million random cases (the discovered test runs 1e5).
if(TARGET test_nbody)
  add_test(NAME KeplerDrift.MillionRandomCases
           COMMAND test_nbody --gtest_filter=KeplerDrift.RandomCasesAgainstLongDoubleReference)
  set_tests_properties(KeplerDrift.MillionRandomCases PROPERTIES
    LABELS "nbody;long" ENVIRONMENT "ORBITA_KEPLER_CASES=1000000;OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
endif()

# The Hernquist sphere at the issue's 1e5 particles (the discovered test runs 2e4): ~10 minutes,
# label `manual`, which scripts/test.sh (and so CI) leaves out: `ctest -L manual` runs it.
if(TARGET test_sim)
  add_test(NAME HernquistEquilibrium.HundredThousandParticles
           COMMAND test_sim --gtest_filter=HernquistEquilibrium.*)
  set_tests_properties(HernquistEquilibrium.HundredThousandParticles PROPERTIES
    LABELS "manual" ENVIRONMENT "ORBITA_HERNQUIST_N=100000;OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
  # A disc in a static halo for 1 Gyr, 2e4 particles: minutes.
  add_test(NAME StaticHaloDisc.OneGyr
           COMMAND test_sim --gtest_filter=StaticHaloDisc.* --gtest_also_run_disabled_tests)
  set_tests_properties(StaticHaloDisc.OneGyr PROPERTIES
    LABELS "manual" ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
endif()

# The reduced sanitizer test set (label `sanitize`): read by ctest after the discovered tests, so it
# can label them by name. Listed, with the reasons for the choice, in sanitize_tests.cmake.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/sanitize_tests.cmake)

# The fuzz corpora (issue 14): generated scenes and damaged snapshots through orbita::cli.
add_subdirectory(fuzz)
# Registered here, not in tests/fuzz: the sanitizer set (sanitize_tests.cmake) can label only
# the tests of this directory.
# A huge allocation in the child must fail cleanly: RLIMIT_AS (4 GiB) in a plain build; under
# AddressSanitizer, whose shadow memory rules RLIMIT_AS out, the allocator's own bound.
set(fuzz_env "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive;DISPLAY="
    "ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=4096:detect_leaks=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
foreach(corpus IN ITEMS scenes snapshots)
  string(SUBSTRING ${corpus} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${corpus} 1 -1 rest)
  # Instrumented code runs several times slower: the bound that tells a hang is wider there.
  # Under the sanitizers, where a memory error shows: 9 mutants of each of the 17 scenes (153;
  # the 18 mutation kinds rotate across the scenes, so each kind runs on 8 or 9 of them; a galaxy
  # scene's check builds its galaxy, up to ~15 s instrumented) and --per-snapshot 50 damaged
  # copies of each base run's snapshot (165 in all: every special damage of the layout, ~40 per
  # base, is always included, so a lower count saves little). The plain build, which also
  # renders (the sanitizer build has no render module), runs 9 per scene and --per-snapshot 24
  # (138) with the same seed. Both counts are set to stay inside CI's time.
  if(ORBITA_SANITIZE)
    add_test(NAME Fuzz.${first}${rest} COMMAND fuzz_cli ${corpus} --timeout 60 --per-scene 9
                                                 --per-snapshot 50)
  else()
    add_test(NAME Fuzz.${first}${rest} COMMAND fuzz_cli ${corpus} --per-scene 9 --per-snapshot 24)
  endif()
  # Two children at a time: ctest -j2 gives the pair of cores to it alone.
  set_tests_properties(Fuzz.${first}${rest} PROPERTIES LABELS "fuzz;sanitize" ENVIRONMENT "${fuzz_env}"
                       TIMEOUT 600 PROCESSORS 2)
endforeach()

# The gas driver on several MPI ranks (label `mpi`): orbita under mpirun against one rank.
if(ORBITA_WITH_MPI AND TARGET orbita)
  foreach(t sedov_ranks restart_ranks evrard_ranks essential_ranks disc_ranks sinks_ranks output_ranks
            crossing_ranks galaxy_ranks refusals)
    add_test(NAME Mpi.${t}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/${t}.sh $<TARGET_FILE:orbita>
                     ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi_work/${t})
    set_tests_properties(Mpi.${t} PROPERTIES LABELS "mpi" RUN_SERIAL TRUE)
  endforeach()
endif()
