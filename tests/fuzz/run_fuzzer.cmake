# Runs one fuzz target for a CTest test (tests/fuzz/CMakeLists.txt).
#   cmake -DFUZZER=<exe> -DSEED=<corpus dir> -DWORK=<dir in the build tree> -DMODE=replay|fuzz
#         [-DSECONDS=n -DMAX_LEN=n -DDICT=<file> -DFUZZ_SEED=n] -P run_fuzzer.cmake
# replay: every seed file once, in a fixed order. fuzz: mutates a COPY of the seed corpus (in
# WORK, so the source tree is never written) for SECONDS; a crash is saved in WORK/artifacts.
file(GLOB seeds LIST_DIRECTORIES false "${SEED}/*")
list(SORT seeds)
if(NOT seeds)
  message(FATAL_ERROR "no seed inputs in ${SEED}")
endif()

if(MODE STREQUAL "replay")
  list(LENGTH seeds count)
  message(STATUS "replaying ${count} inputs of ${SEED}")
  execute_process(COMMAND ${FUZZER} ${seeds} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${FUZZER} failed (${rc}) on an input of ${SEED}: see the output above")
  endif()
  return()
endif()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
set(options -max_total_time=${SECONDS} -rss_limit_mb=2048 -timeout=20 -max_len=${MAX_LEN}
            -print_final_stats=1 -artifact_prefix=${WORK}/artifacts/)
if(DICT)
  list(APPEND options -dict=${DICT})
endif()
if(FUZZ_SEED)
  list(APPEND options -seed=${FUZZ_SEED})  # a fixed seed repeats a run (libFuzzer prints its seed)
endif()
execute_process(COMMAND ${FUZZER} ${options} ${WORK}/corpus RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(GLOB artifacts ${WORK}/artifacts/*)
  if(NOT artifacts)
    message(FATAL_ERROR "${FUZZER} failed (exit ${rc}) without a failing input: see its output above")
  endif()
  message(FATAL_ERROR "${FUZZER} found a failing input (exit ${rc}): ${artifacts}\n"
                      "Reproduce: ${FUZZER} <input>; fix it, then add the input as "
                      "${SEED}/regression-<what>.")
endif()
