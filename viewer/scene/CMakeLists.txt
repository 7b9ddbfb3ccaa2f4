# nb_viewer_scene: what changed in the world, copied into the renderer's scene (changed
# slot ranges only); labels (Qt's painter rasterizes them), the SVG export of a view and
# screenshot delivery. No Qt widgets, no GL calls of its own.
find_package(Qt6 REQUIRED COMPONENTS Gui)

add_library(nb_viewer_scene STATIC
  camera_state.cpp camera_state.h
  element_highlight.h
  element_labels.cpp element_labels.h
  label_budget.h
  label_image.cpp label_image.h
  screenshot_delivery.cpp screenshot_delivery.h
  scene_grid.h
  scene_sync.cpp scene_sync.h
  svg_export.cpp svg_export.h)
nubuck_set_defaults(nb_viewer_scene)
target_link_libraries(nb_viewer_scene PUBLIC nb_viewer_world nb_viewer_core nb_viewer_render nb_viewer_input
  PRIVATE Qt6::Gui)
