# nb_viewer_render: the OpenGL 3.3 core renderer. Knows no Qt widgets and not the world:
# it draws a RenderScene with whatever GL context is current (Qt's, or the EGL
# surfaceless one of egl_headless_context.h). GL entry points come from libepoxy.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(glm REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Gui)

add_library(nb_viewer_render STATIC
  buffer_texture.cpp buffer_texture.h
  depth_copy.cpp depth_copy.h
  depth_peel_targets.cpp depth_peel_targets.h
  egl_headless_context.cpp egl_headless_context.h
  frame_look.h
  frame_stats.h
  frame_timing.cpp frame_timing.h
  gl_name.cpp gl_name.h
  gl_read_back.h
  gpu_buffer.cpp gpu_buffer.h
  offscreen_renderer.cpp offscreen_renderer.h
  readable_detail.h
  render_mesh.cpp render_mesh.h
  render_scene.cpp render_scene.h
  renderer.cpp renderer.h
  rgba_image.cpp rgba_image.h
  shader_program.cpp shader_program.h
  triangle_depth_order.cpp triangle_depth_order.h
  vertex_normals.cpp vertex_normals.h)
nubuck_set_defaults(nb_viewer_render)
target_include_directories(nb_viewer_render PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(nb_viewer_render
  PUBLIC PkgConfig::EPOXY glm::glm
  PRIVATE nb_shaders Qt6::Gui)
