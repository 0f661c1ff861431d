# Runs FUZZER once on every file of CORPUS (libFuzzer's reproduce mode: no mutation, no new files),
# with the limits of the fuzz runs; fails when an input crashes, times out or runs out of memory.
#   cmake -DFUZZER=build-fuzz/bin/fuzz_map -DCORPUS=tests/fuzz/corpus/map -P tests/fuzz/replay_corpus.cmake
file(GLOB inputs LIST_DIRECTORIES false ${CORPUS}/*)
list(LENGTH inputs count)
if(count EQUAL 0)
  message(FATAL_ERROR "no inputs in ${CORPUS}")
endif()
execute_process(COMMAND ${FUZZER} -rss_limit_mb=4096 -malloc_limit_mb=4096 -timeout=30 ${inputs}
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (${result}) on an input of ${CORPUS}:\n${output}")
endif()
message(STATUS "${count} inputs of ${CORPUS} replayed")
