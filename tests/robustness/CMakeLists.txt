# Robustness tests (label `robustness`, see README.md): hostile input against a real viewer
# process, and fault injection (kill -9 of a client or of the viewer). The fuzz target and
# its regression replay live in tests/fuzz.
if(NOT NUBUCK_BUILD_TESTS)
  return()
endif()
find_package(cppzmq REQUIRED)

# Hand-built (also deliberately broken) protocol frames, shared with tests/fuzz.
add_library(nb_test_frames STATIC frame_builder.cpp frame_builder.h)
nubuck_set_defaults(nb_test_frames)
target_include_directories(nb_test_frames PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(nb_test_frames PRIVATE nb_proto)

if(NOT NUBUCK_BUILD_VIEWER)
  return()
endif()

# A libnbclient program the fault tests start and kill: streams vertex moves until SIGTERM.
add_executable(nubuck-robustness-client robustness_client.cpp)
nubuck_set_defaults(nubuck-robustness-client)
target_link_libraries(nubuck-robustness-client PRIVATE nbclient)

nubuck_add_gtest(nb_robustness_hostile_test LABELS robustness TIMEOUT 300
  SOURCES hostile_input_test.cpp viewer_fixture.h
  LIBRARIES nb_test_frames nb_test_support nbclient cppzmq)
nubuck_add_gtest(nb_robustness_fault_test LABELS robustness TIMEOUT 300
  SOURCES fault_injection_test.cpp viewer_fixture.h
  LIBRARIES nb_test_support nbclient)
foreach(t nb_robustness_hostile_test nb_robustness_fault_test)
  target_include_directories(${t} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(${t} nubuck nubuck-robustness-client)
  target_compile_definitions(${t} PRIVATE "NB_VIEWER_BINARY=\"$<TARGET_FILE:nubuck>\""
    "NB_BIN_DIR=\"${NUBUCK_BIN_DIR}\"")
endforeach()
