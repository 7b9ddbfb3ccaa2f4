# nb_viewer_tools: what is drawn under the cursor (picking), the selection tool (right
# click, Shift, outliner selection, object and edit mode, vertex editor drags) and the
# mouse and keys forwarded to the active operator, sent to clients through the core. No Qt.
add_library(nb_viewer_tools STATIC
  operator_input.cpp operator_input.h
  selection_tool.cpp selection_tool.h
  transform_gizmo.cpp transform_gizmo.h
  world_picking.cpp world_picking.h)
nubuck_set_defaults(nb_viewer_tools)
target_link_libraries(nb_viewer_tools PUBLIC nb_viewer_world nb_viewer_input nb_viewer_core)
