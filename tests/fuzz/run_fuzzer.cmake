# Runs the libFuzzer target for a bounded time (the robustness test `fuzz_frame_bounded`).
# Usage: cmake -DFUZZER=<nubuck-fuzz-frame> -DSEEDS=<corpus dir> -DREGRESSIONS=<dir>
#              -DWORK_DIR=<dir> -DSECONDS=<n> -P run_fuzzer.cmake
# New inputs go to WORK_DIR/corpus (the committed seeds stay untouched). A crash fails the
# test and names the input to commit under tests/fuzz/regressions/.
if(NOT EXISTS "${FUZZER}")
  message("FUZZER NOT BUILT: ${FUZZER} is missing; build it with\n"
          "  cmake --preset fuzz && cmake --build build/fuzz --target nubuck-fuzz-frame")
  return()
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/corpus" "${WORK_DIR}/artifacts")
math(EXPR hard_timeout "${SECONDS} + 120")
execute_process(
  COMMAND "${FUZZER}" -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048
          -max_len=16384 -print_final_stats=1 "-artifact_prefix=${WORK_DIR}/artifacts/"
          "${WORK_DIR}/corpus" "${SEEDS}" "${REGRESSIONS}"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT ${hard_timeout})
string(REGEX MATCHALL "stat::[a-z_]+: *[0-9]+" stats "${err}")
string(REPLACE ";" "\n" stats "${stats}")
message("${stats}")
file(GLOB artifacts "${WORK_DIR}/artifacts/*")
if(NOT status EQUAL 0 OR artifacts)
  string(LENGTH "${err}" n)
  if(n GREATER 20000)
    math(EXPR from "${n} - 20000")
    string(SUBSTRING "${err}" ${from} 20000 err)
  endif()
  message(FATAL_ERROR "the fuzzer failed (${status}):\n${err}\n"
          "Inputs: ${artifacts}\nCommit each under tests/fuzz/regressions/ with a name "
          "saying what it hit; nb_fuzz_regression_test then replays it.")
endif()
string(REGEX MATCH "stat::number_of_executed_units: *([0-9]+)" _ "${err}")
if(NOT CMAKE_MATCH_1 OR CMAKE_MATCH_1 LESS 1000)
  message(FATAL_ERROR "the fuzzer ran only '${CMAKE_MATCH_1}' inputs:\n${err}")
endif()
message("fuzzed ${CMAKE_MATCH_1} inputs in ${SECONDS} s without a crash")
