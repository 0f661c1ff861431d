# libFuzzer targets, one per input the tool reads (docs/FUZZING.md); built only with
# -DSENSORPLAN_BUILD_FUZZERS=ON and clang, which also compiles every library with
# -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt).
set(SENSORPLAN_FUZZ_TARGETS map scene urdf mesh cli_args)
set(SENSORPLAN_FUZZ_LIBS_map sensorplan_core)
set(SENSORPLAN_FUZZ_LIBS_scene sensorplan::arm)
set(SENSORPLAN_FUZZ_LIBS_urdf sensorplan::arm)
set(SENSORPLAN_FUZZ_LIBS_mesh sensorplan::arm)
set(SENSORPLAN_FUZZ_LIBS_cli_args sensorplan_cli_lib)

add_custom_target(fuzzers)
foreach(target ${SENSORPLAN_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${SENSORPLAN_FUZZ_LIBS_${target}})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE SENSORPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fuzzers fuzz_${target})
  # The committed corpus replayed, each input once (no fuzzing): a regression test of every finding.
  add_test(NAME fuzz_corpus_${target}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${target}>
            -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_corpus.cmake)
  # Leaks off, as in scripts/sanitizer_suite.sh: OMPL's and Boost's static singletons live until exit.
  set_tests_properties(fuzz_corpus_${target} PROPERTIES TIMEOUT 600
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
