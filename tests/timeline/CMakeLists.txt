# The timeline (label `timeline`): the viewer's history of steps, shown again exactly; a
# recording played by the viewer's own clock into a video (`nubuck-replay --video`),
# decoded again with FFmpeg's libraries.
if(TARGET delaunay3_demo)
  nubuck_add_gtest(nb_timeline_history_test LABELS timeline
    SOURCES history_test.cpp
    LIBRARIES nb_viewer_core nb_test_support)
  add_dependencies(nb_timeline_history_test delaunay3_demo)
endif()

nubuck_add_gtest(nb_timeline_playback_test LABELS timeline
  SOURCES history_playback_test.cpp
  LIBRARIES nb_viewer_core)
nubuck_add_gtest(nb_timeline_element_history_test LABELS timeline
  SOURCES element_history_test.cpp
  LIBRARIES nb_viewer_core)

find_package(PkgConfig REQUIRED)
pkg_check_modules(NB_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

nubuck_add_gtest(nb_timeline_video_test LABELS timeline
  SOURCES recording_video_test.cpp video_request_test.cpp decoded_video.cpp decoded_video.h
  LIBRARIES nb_test_support nbclient nb_viewer_render PkgConfig::NB_TEST_FFMPEG
  TIMEOUT 300)
target_include_directories(nb_timeline_video_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/render")
target_compile_definitions(nb_timeline_video_test PRIVATE
  NB_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NB_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(nb_timeline_video_test nubuck nubuck-replay)
