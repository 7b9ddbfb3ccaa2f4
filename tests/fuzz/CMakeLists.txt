# The libFuzzer target over the viewer's decode + validate + apply path, its seed
# corpus and regression inputs (see tests/robustness/README.md).
#   nubuck-fuzz-frame        clang only (preset `fuzz`): -fsanitize=fuzzer,address,undefined
#   nubuck-fuzz-seeds        writes the seed corpus (corpus/ was produced by it)
#   nb_fuzz_regression_test  replays corpus/ and every file under regressions/ (where every
#                            crash input the fuzzer finds is kept) in the normal build
#   fuzz_frame_bounded       runs the fuzzer for 60 s (skipped when it is not built)
if(NOT NUBUCK_BUILD_VIEWER)
  return()
endif()

if(NUBUCK_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NUBUCK_BUILD_FUZZ needs clang (use the `fuzz` preset)")
  endif()
  add_executable(nubuck-fuzz-frame fuzz_frame_target.cpp)
  nubuck_set_defaults(nubuck-fuzz-frame)
  target_include_directories(nubuck-fuzz-frame PRIVATE "${PROJECT_SOURCE_DIR}")
  target_compile_options(nubuck-fuzz-frame PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(nubuck-fuzz-frame PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(nubuck-fuzz-frame PRIVATE nb_viewer_net nb_viewer_world)
endif()

if(NOT NUBUCK_BUILD_TESTS)
  return()
endif()

add_executable(nubuck-fuzz-seeds fuzz_seed_generator.cpp)
nubuck_set_defaults(nubuck-fuzz-seeds)
target_link_libraries(nubuck-fuzz-seeds PRIVATE nb_test_frames nbclient)

nubuck_add_gtest(nb_fuzz_regression_test LABELS robustness
  SOURCES fuzz_regression_test.cpp
  LIBRARIES nb_viewer_net nb_viewer_world)
target_include_directories(nb_fuzz_regression_test PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(nb_fuzz_regression_test PRIVATE
  "NB_FUZZ_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\"")

if(NUBUCK_BUILD_FUZZ)
  set(fuzzer "$<TARGET_FILE:nubuck-fuzz-frame>")
else()
  set(NUBUCK_FUZZ_BINARY "${PROJECT_SOURCE_DIR}/build/fuzz/bin/nubuck-fuzz-frame" CACHE FILEPATH
    "The libFuzzer target built by the `fuzz` preset, run by fuzz_frame_bounded")
  set(fuzzer "${NUBUCK_FUZZ_BINARY}")
endif()
nubuck_add_test(fuzz_frame_bounded
  COMMAND ${CMAKE_COMMAND} -DFUZZER=${fuzzer} -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus
          -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz-run -DSECONDS=60
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake
  LABELS robustness TIMEOUT 300)
set_tests_properties(fuzz_frame_bounded PROPERTIES SKIP_REGULAR_EXPRESSION "FUZZER NOT BUILT")
