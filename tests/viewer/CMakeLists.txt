# Viewer tests without GL: the world, the decoder, and the real ViewerCore driven by an
# in-test ZeroMQ peer that sends real protobuf frames.
find_package(cppzmq REQUIRED)

nubuck_add_gtest(nb_viewer_world_test LABELS viewer
  SOURCES exact_offset_test.cpp mesh_graph_test.cpp world_test.cpp models_test.cpp
          open_hash_table_test.cpp result_test.cpp
  LIBRARIES nb_viewer_world
  TIMEOUT 300)
target_include_directories(nb_viewer_world_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

nubuck_add_gtest(nb_viewer_core_test LABELS viewer
  SOURCES config_variables_test.cpp decoder_test.cpp lecture_codec_test.cpp recording_player_test.cpp
          viewer_core_test.cpp golden_diff_test.cpp
  LIBRARIES nb_viewer_core nb_viewer_net nb_proto cppzmq)
target_include_directories(nb_viewer_core_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                           "${PROJECT_SOURCE_DIR}/tests/golden_diffs")
target_compile_definitions(nb_viewer_core_test PRIVATE
  NB_GOLDEN_DIFFS_DIR="${PROJECT_SOURCE_DIR}/tests/golden_diffs")

# libnbclient's public enums and the viewer's count alike (its public headers only).
nubuck_add_gtest(nb_viewer_enum_numbering_test LABELS viewer
  SOURCES enum_numbering_test.cpp
  LIBRARIES nb_viewer_world)
target_include_directories(nb_viewer_enum_numbering_test PRIVATE
  "${PROJECT_SOURCE_DIR}/libnbclient/include")

nubuck_add_gtest(nb_viewer_selection_test LABELS viewer
  SOURCES selection_tool_test.cpp
  LIBRARIES nb_viewer_tools nb_proto cppzmq)
target_include_directories(nb_viewer_selection_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

# Folders are layers: a file includes only the folders viewer/layers.cmake allows its own.
add_test(NAME viewer_layers
         COMMAND ${CMAKE_COMMAND} -DVIEWER_DIR=${PROJECT_SOURCE_DIR}/viewer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layers_check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(viewer_layers PROPERTIES LABELS viewer)
