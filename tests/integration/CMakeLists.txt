# Integration tests: the real `nubuck` process (NUBUCK_VIEWER_BINARY) on real sockets,
# driven by test peers that send real protobuf frames.
find_package(cppzmq REQUIRED)

nubuck_add_gtest(nb_integration_viewer_test LABELS integration
  SOURCES viewer_process_test.cpp
  LIBRARIES nb_viewer_net nb_viewer_world nb_viewer_render nb_proto cppzmq
  TIMEOUT 180)
# nb_viewer_render: the screenshot test reads the PNG and asks EGL itself whether this
# machine can render headless.
target_include_directories(nb_integration_viewer_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/viewer"
  "${PROJECT_SOURCE_DIR}/tests/support")
add_dependencies(nb_integration_viewer_test nubuck)
if(TARGET nubuck-operators)
  add_dependencies(nb_integration_viewer_test nubuck-operators)  # nubuck FILE... loads with it
endif()

# Recordings and nubuck-replay against the real viewer.
nubuck_add_gtest(nb_integration_recording_test LABELS integration client
  SOURCES recording_test.cpp
  LIBRARIES nb_test_support nbclient
  TIMEOUT 180)
add_dependencies(nb_integration_recording_test nubuck nubuck-replay)

# Access tokens and the encrypted client endpoint of a viewer beyond loopback.
find_package(cppzmq REQUIRED)
nubuck_add_gtest(nb_integration_access_test LABELS integration classroom
  SOURCES access_test.cpp
  LIBRARIES nb_test_support nbclient cppzmq
  TIMEOUT 180)
add_dependencies(nb_integration_access_test nubuck nubuck-operators)
