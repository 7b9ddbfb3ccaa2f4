# nb_viewer_input: camera model, camera controller (orbit/pan/zoom, numpad views) and
# picking math. Plain GLM math: no GL, no Qt, so it is tested anywhere.
find_package(glm REQUIRED)

add_library(nb_viewer_input STATIC
  camera.cpp camera.h
  camera_controller.cpp camera_controller.h
  picking.cpp picking.h)
nubuck_set_defaults(nb_viewer_input)
target_include_directories(nb_viewer_input PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(nb_viewer_input PUBLIC glm::glm)
