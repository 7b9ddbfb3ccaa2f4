# nubuck-bench, the benchmark program (see README.md), and its smoke test (label `bench`):
# the program runs on the small size and writes JSON that the test parses. The figures
# themselves are not pass/fail.
if(NOT NUBUCK_BUILD_BENCH OR NOT NUBUCK_BUILD_VIEWER)
  return()
endif()
find_package(cppzmq REQUIRED)

find_package(CGAL REQUIRED)

add_executable(nubuck-bench
  adapter_benchmark.cpp adapter_benchmark.h
  bench_main.cpp
  bench_report.cpp bench_report.h
  classroom_benchmark.cpp classroom_benchmark.h
  event_benchmark.cpp event_benchmark.h
  frame_benchmark.cpp frame_benchmark.h
  history_benchmark.cpp history_benchmark.h
  operator_benchmark.cpp operator_benchmark.h
  raw_zmq_baseline.cpp raw_zmq_baseline.h
  video_benchmark.cpp video_benchmark.h
  viewer_benchmarks.cpp viewer_benchmarks.h
  bench_config.h torus_mesh.h torus_world.h)
nubuck_set_defaults(nubuck-bench)
target_include_directories(nubuck-bench PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(nubuck-bench PRIVATE CGAL::CGAL nbclient nb_viewer_core nb_viewer_net nb_viewer_scene nb_viewer_headless nb_test_browser nb_test_support cppzmq)
# The benchmark needs the viewer it measures.
add_dependencies(nubuck-bench nubuck nubuck-relay)
# The operator figures: the operator host process and its bare CGAL baselines.
if(TARGET nb_operator_host)
  target_link_libraries(nubuck-bench PRIVATE nb_operator_host)
  target_compile_definitions(nubuck-bench PRIVATE NUBUCK_BENCH_OPERATORS=1)
  add_dependencies(nubuck-bench nubuck-operators)
endif()

if(NUBUCK_BUILD_TESTS)
  nubuck_add_test(bench_smoke
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:nubuck-bench>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/smoke
            -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke_test.cmake
    LABELS bench TIMEOUT 180)
endif()
