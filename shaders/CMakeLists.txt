# nb_shaders: the GLSL sources of the renderer, embedded into the library at build time so
# the viewer needs no files at run time. The renderer asks for a source by file name
# (e.g. "faces.frag"); tests/render compiles and links every program on a real context.
set(NUBUCK_SHADER_FILES
  background.vert
  background.frag
  faces.vert
  faces.frag
  peel_composite.frag
  lines.vert
  lines.geom
  lines.frag
  points.vert
  points.geom
  points.frag
  impostors.vert
  impostors.geom
  impostors.frag
  labels.vert
  labels.frag
  bare.vert
  bare.frag
  grid.vert
  grid.frag

  gizmo.vert
  gizmo.frag)

set(shader_paths "")
foreach(file IN LISTS NUBUCK_SHADER_FILES)
  list(APPEND shader_paths "${CMAKE_CURRENT_SOURCE_DIR}/${file}")
endforeach()

set(embedded_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp")
add_custom_command(
  OUTPUT "${embedded_cpp}"
  COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${embedded_cpp}" "-DINPUTS=${shader_paths}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  DEPENDS ${shader_paths} "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(nb_shaders STATIC "${embedded_cpp}" embedded_shaders.h embedded_shaders_lookup.cpp)
nubuck_set_defaults(nb_shaders)
target_include_directories(nb_shaders PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(nb_shaders PUBLIC cxx_std_20)
