# Renderer tests (label `render`). *GlTest* tests need a GL context; they make their own
# with EGL surfaceless, so they need no display. camera_test is pure math, scene_sync_test
# needs no GL.
nubuck_add_gtest(nb_render_shader_test LABELS render
  SOURCES shader_compile_gl_test.cpp
  LIBRARIES nb_viewer_render nb_shaders)
nubuck_add_gtest(nb_render_golden_test LABELS render TIMEOUT 180
  SOURCES render_golden_gl_test.cpp golden_image.h
  LIBRARIES nb_viewer_render nb_viewer_input)
nubuck_add_gtest(nb_render_renderer_test LABELS render TIMEOUT 180
  SOURCES renderer_gl_test.cpp
  LIBRARIES nb_viewer_render nb_viewer_input)
nubuck_add_gtest(nb_render_element_style_test LABELS render
  SOURCES element_style_gl_test.cpp
  LIBRARIES nb_viewer_render nb_viewer_input)
nubuck_add_gtest(nb_render_camera_test LABELS render
  SOURCES camera_test.cpp
  LIBRARIES nb_viewer_input)
nubuck_add_gtest(nb_render_transparency_test LABELS render
  SOURCES transparency_gl_test.cpp
  LIBRARIES nb_viewer_render nb_viewer_input)
foreach(test_target nb_render_golden_test nb_render_renderer_test nb_render_transparency_test
    nb_render_element_style_test)
  target_compile_definitions(${test_target} PRIVATE
    "NB_TEST_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"" "NB_TEST_BINARY_DIR=\"${PROJECT_BINARY_DIR}\"")
endforeach()
find_package(Qt6 REQUIRED COMPONENTS Gui)
nubuck_add_gtest(nb_render_scene_sync_test LABELS render
  SOURCES scene_sync_gl_test.cpp
  LIBRARIES nb_viewer_scene Qt6::Gui)
target_include_directories(nb_render_scene_sync_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
target_compile_definitions(nb_render_scene_sync_test PRIVATE
  "NB_TEST_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"" "NB_TEST_BINARY_DIR=\"${PROJECT_BINARY_DIR}\"")
# The scene sync without GL: render meshes keep their writes queued until a renderer uploads
# them, so this runs anywhere (no context, no display).
nubuck_add_gtest(nb_render_scene_sync_pure_test LABELS render viewer
  SOURCES scene_sync_test.cpp
  LIBRARIES nb_viewer_scene)
target_include_directories(nb_render_scene_sync_pure_test PRIVATE
  "${PROJECT_SOURCE_DIR}/tests/support")
nubuck_add_gtest(nb_render_svg_export_test LABELS render
  SOURCES svg_export_test.cpp
  LIBRARIES nb_viewer_scene Qt6::Gui)
target_include_directories(nb_render_svg_export_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/viewer")
# The headless host behind the real core, driven by a ZeroMQ client (no display needed).
find_package(cppzmq REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Gui)
nubuck_add_gtest(nb_render_headless_host_test LABELS render
  SOURCES headless_host_test.cpp
  LIBRARIES nb_viewer_headless nb_viewer_core nb_proto cppzmq Qt6::Gui)
target_include_directories(nb_render_headless_host_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/gui")
nubuck_add_gtest(nb_render_readable_defaults_test LABELS render
  SOURCES readable_defaults_gl_test.cpp golden_image.h
  LIBRARIES nb_viewer_scene)
target_compile_definitions(nb_render_readable_defaults_test PRIVATE
  "NB_TEST_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"" "NB_TEST_BINARY_DIR=\"${PROJECT_BINARY_DIR}\"")
