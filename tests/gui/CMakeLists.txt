# GUI tests (label `gui`): Qt Test binaries driving real widgets under X. The test run
# provides DISPLAY (one Xvfb for the whole suite); each binary creates its QApplication
# in main(), never at static initialization.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)

function(nubuck_add_gui_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  nubuck_set_defaults(${name})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} Qt6::Test Qt6::Widgets)
  # xcb under the run's Xvfb, not offscreen: that platform has no GL (see ARCHITECTURE.md,
  # "Tests without a display").
  nubuck_add_test(${name} COMMAND ${name} -platform xcb LABELS gui ${ARG_LABELS} TIMEOUT 120)
  # The suite's one display has one keyboard focus: two GUI tests activating their windows
  # at once would take it from each other (shortcuts only reach the active window).
  set_tests_properties(${name} PROPERTIES RESOURCE_LOCK nubuck_display_focus)
endfunction()

nubuck_add_gui_test(nb_gui_render_view_test
  SOURCES render_view_gui_test.cpp
  LIBRARIES nb_viewer_ui)
target_include_directories(nb_gui_render_view_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")

find_package(cppzmq REQUIRED)
nubuck_add_gui_test(nb_gui_main_window_test
  SOURCES main_window_gui_test.cpp protocol_peer.h window_rig.h
  LIBRARIES nb_viewer_ui nb_viewer_core nb_proto cppzmq)

# Step checkpoints answered by the Stepping toolbar: raw protocol peers and a real nb::Session.
nubuck_add_gui_test(nb_gui_step_controls_test
  SOURCES step_controls_gui_test.cpp protocol_peer.h window_rig.h
  LIBRARIES nb_viewer_ui nb_viewer_core nb_proto cppzmq nubuck::client
  LABELS integration)

# The timeline: steps of the past shown read-only, Shift+F10 / F10, the strip.
nubuck_add_gui_test(nb_gui_timeline_test
  SOURCES timeline_gui_test.cpp protocol_peer.h window_rig.h
  LIBRARIES nb_viewer_ui nb_viewer_core nb_proto cppzmq
  LABELS timeline)

# File > Export Video... and a client's VideoQuery in the window; the files are decoded
# with FFmpeg's libraries (tests/timeline/decoded_video.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(NB_GUI_FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
nubuck_add_gui_test(nb_gui_video_export_test
  SOURCES video_export_gui_test.cpp protocol_peer.h window_rig.h
    ${PROJECT_SOURCE_DIR}/tests/timeline/decoded_video.cpp
  LIBRARIES nb_viewer_ui nb_viewer_core nb_proto cppzmq PkgConfig::NB_GUI_FFMPEG
  LABELS timeline)
target_include_directories(nb_gui_video_export_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/timeline")

# The built-in operators end to end: the main window with the real operator host process.
if(TARGET nubuck-operators)
  function(nubuck_add_operator_gui_test name source)
    nubuck_add_gui_test(${name}
      SOURCES ${source} operator_host_rig.h view_clicks.h window_rig.h
      LIBRARIES nb_viewer_ui nb_viewer_operator_process nb_operator_host
      LABELS operators integration)
    target_compile_definitions(${name} PRIVATE
      NUBUCK_OPERATORS_PROGRAM="$<TARGET_FILE:nubuck-operators>")
    add_dependencies(${name} nubuck-operators)
  endfunction()
  nubuck_add_operator_gui_test(nb_gui_operators_test operators_gui_test.cpp)
  # The thesis' wedge built from a cube by mouse and keyboard alone, then saved as .geom.
  nubuck_add_operator_gui_test(nb_gui_wedge_from_cube_test wedge_from_cube_gui_test.cpp)
  # The transform gizmo's handles in the window, on the operator host's cube.
  nubuck_add_operator_gui_test(nb_gui_transform_gizmo_test transform_gizmo_gui_test.cpp)
  # Files opened and saved the desktop way (File menu, panel file paths, drops, recent files).
  nubuck_add_operator_gui_test(nb_gui_files_test files_gui_test.cpp)
endif()

# The vertex editor with the vdh_demo sample as the client.
if(TARGET vdh_demo)
  nubuck_add_gui_test(nb_gui_vertex_editor_test
    SOURCES vertex_editor_gui_test.cpp window_rig.h
    LIBRARIES nb_viewer_ui)
  target_compile_definitions(nb_gui_vertex_editor_test PRIVATE
    VDH_DEMO_PROGRAM="$<TARGET_FILE:vdh_demo>")
  add_dependencies(nb_gui_vertex_editor_test vdh_demo)
endif()

# A student's window at a real lecture (presenter and student cores in this process).
find_package(Qt6 REQUIRED COMPONENTS Network)
nubuck_add_gui_test(nb_gui_lecture_test
  SOURCES lecture_gui_test.cpp
  LIBRARIES nb_viewer_ui nb_viewer_core Qt6::Network
  LABELS classroom)

# A sample under the Stepping toolbar: the main window with the sample as a child process.
if(TARGET preparata_hong AND TARGET lawson_flips)
  nubuck_add_gui_test(nb_gui_sample_stepping_test
    SOURCES sample_stepping_gui_test.cpp window_rig.h
    LIBRARIES nb_viewer_ui nb_viewer_core nb_test_support
    LABELS samples integration)
  target_compile_definitions(nb_gui_sample_stepping_test PRIVATE
    PREPARATA_HONG_PROGRAM="$<TARGET_FILE:preparata_hong>"
    LAWSON_FLIPS_PROGRAM="$<TARGET_FILE:lawson_flips>")
  add_dependencies(nb_gui_sample_stepping_test preparata_hong lawson_flips)
endif()
