# The viewer's hosts of the renderer, in these libraries:
#   nb_viewer_scene_sync  world -> render scene adapter (no Qt widgets, no GL calls of its own;
#                         Qt's painter rasterizes the text labels), and world -> SVG export
#   nb_viewer_picking     what is drawn under the cursor (world + picking math; no Qt, no GL)
#   nb_viewer_selection   the selection tool (right button, outliner clicks, vertex editor
#                         drags) and the mouse/key input forwarded to the active operator,
#                         sent to clients through the core (no Qt)
#   nb_viewer_headless    the ViewerHost of `nubuck --headless` (EGL surfaceless)
#   nb_viewer_widgets     Qt widgets that need no ViewerCore: render view, outliner, log
#   nb_viewer_ui          the main window (a ViewerHost), its operator panel (sends widget
#                         events through the core), its step controls (answer step
#                         checkpoints through the core), its console (configuration
#                         variables) and the core's event pump
# ViewerCore itself comes from viewer/app; the executable links it.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets)

add_library(nb_viewer_scene_sync STATIC
  camera_state.cpp camera_state.h
  element_labels.cpp element_labels.h
  label_budget.h
  label_image.cpp label_image.h
  screenshot_delivery.cpp screenshot_delivery.h
  scene_sync.cpp scene_sync.h
  svg_export.cpp svg_export.h)
nubuck_set_defaults(nb_viewer_scene_sync)
target_include_directories(nb_viewer_scene_sync PUBLIC "${PROJECT_SOURCE_DIR}/viewer")
target_link_libraries(nb_viewer_scene_sync PUBLIC nb_viewer_world nb_viewer_render nb_viewer_input
  PRIVATE nb_viewer_picking Qt6::Gui)

add_library(nb_viewer_headless STATIC headless_host.cpp headless_host.h)
nubuck_set_defaults(nb_viewer_headless)
target_link_libraries(nb_viewer_headless PUBLIC nb_viewer_scene_sync)

add_library(nb_viewer_picking STATIC world_picking.cpp world_picking.h)
nubuck_set_defaults(nb_viewer_picking)
target_include_directories(nb_viewer_picking PUBLIC "${PROJECT_SOURCE_DIR}/viewer")
target_link_libraries(nb_viewer_picking PUBLIC nb_viewer_world nb_viewer_input)

add_library(nb_viewer_selection STATIC
  operator_input.cpp operator_input.h
  selection_tool.cpp selection_tool.h)
nubuck_set_defaults(nb_viewer_selection)
target_link_libraries(nb_viewer_selection PUBLIC nb_viewer_picking nb_viewer_app)

add_library(nb_viewer_widgets STATIC
  log_widget.cpp log_widget.h
  inspector.cpp inspector.h
  outliner.cpp outliner.h
  render_view.cpp render_view.h)
nubuck_set_defaults(nb_viewer_widgets)
set_target_properties(nb_viewer_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(nb_viewer_widgets
  PUBLIC nb_viewer_scene_sync nb_viewer_picking Qt6::Widgets Qt6::OpenGLWidgets
  PRIVATE Qt6::OpenGL)

add_library(nb_viewer_ui STATIC
  console_widget.cpp console_widget.h
  core_event_pump.cpp core_event_pump.h
  main_window.cpp main_window.h
  operator_panel.cpp operator_panel.h
  step_controls.cpp step_controls.h)
nubuck_set_defaults(nb_viewer_ui)
set_target_properties(nb_viewer_ui PROPERTIES AUTOMOC ON)
target_link_libraries(nb_viewer_ui PUBLIC nb_viewer_widgets nb_viewer_selection nb_viewer_app)
