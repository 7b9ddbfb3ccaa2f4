# libnbclient's tests (label `client`). The unit tests need no peer; the session tests
# run a real ZeroMQ ROUTER peer (TestPeer) on ipc endpoints in unique temp dirs.
set(client_internal "${PROJECT_SOURCE_DIR}/libnbclient/src")

add_library(nbclient_test_peer STATIC test_peer.cpp)
nubuck_set_defaults(nbclient_test_peer)
target_include_directories(nbclient_test_peer PUBLIC "${client_internal}" "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(nbclient_test_peer PUBLIC nbclient nb_proto cppzmq)

add_executable(nbclient_fake_viewer fake_viewer.cpp)
nubuck_set_defaults(nbclient_fake_viewer)
target_link_libraries(nbclient_fake_viewer PRIVATE nbclient_test_peer)

add_executable(nbclient_dead_peer_child dead_peer_child.cpp)
nubuck_set_defaults(nbclient_dead_peer_child)
target_link_libraries(nbclient_dead_peer_child PRIVATE nbclient)

nubuck_add_gtest(nbclient_unit_tests LABELS client
  SOURCES rational_test.cpp graph_test.cpp graph_diff_test.cpp message_roundtrip_test.cpp
          golden_test.cpp golden_diff_test.cpp wire_size_test.cpp
  LIBRARIES nbclient_test_peer)
target_compile_definitions(nbclient_unit_tests PRIVATE
  NB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  NB_GOLDEN_DIFFS_DIR="${PROJECT_SOURCE_DIR}/tests/golden_diffs")
target_include_directories(nbclient_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/golden_diffs")

nubuck_add_gtest(nbclient_session_tests LABELS client
  SOURCES session_test.cpp session_wait_test.cpp
  LIBRARIES nbclient_test_peer
  TIMEOUT 60)
target_compile_definitions(nbclient_session_tests PRIVATE
  NB_FAKE_VIEWER="$<TARGET_FILE:nbclient_fake_viewer>"
  NB_DEAD_PEER_CHILD="$<TARGET_FILE:nbclient_dead_peer_child>")
add_dependencies(nbclient_session_tests nbclient_fake_viewer nbclient_dead_peer_child)

# Every public header compiles on its own, seeing only libnbclient/include and the
# standard library (one generated translation unit per header; part of the build).
file(GLOB public_headers RELATIVE "${PROJECT_SOURCE_DIR}/libnbclient/include"
  CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/libnbclient/include/nb/*.h")
set(alone_sources)
foreach(header IN LISTS public_headers)
  string(MAKE_C_IDENTIFIER "${header}" name)
  set(tu "${CMAKE_CURRENT_BINARY_DIR}/headers_alone/${name}.cpp")
  file(CONFIGURE OUTPUT "${tu}" CONTENT "#include \"${header}\"\n")
  list(APPEND alone_sources "${tu}")
endforeach()
add_library(nbclient_headers_alone OBJECT ${alone_sources})
nubuck_set_defaults(nbclient_headers_alone)
target_include_directories(nbclient_headers_alone PRIVATE "${PROJECT_SOURCE_DIR}/libnbclient/include")

nubuck_add_test(nbclient_public_headers
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
          -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/libnbclient/include
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/header_check
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_public_headers.cmake
  LABELS client)

# The benchmark of the issue's speed targets (not a test): prints wire ratio, bytes of a
# one-vertex move and the update-time ratio for 1,000 vs 1,000,000 vertices.
if(NUBUCK_BUILD_BENCH)
  add_executable(nbclient_graph_bench graph_update_bench.cpp)
  nubuck_set_defaults(nbclient_graph_bench)
  target_link_libraries(nbclient_graph_bench PRIVATE nbclient_test_peer)
endif()
