# The viewer `nubuck`: one folder, one library, one layer (see ARCHITECTURE.md). From the
# bottom up; a folder may include only the folders its row names (checked by the test
# viewer_layers in tests/viewer, from viewer/layers.cmake):
#   world     the world: entities, graphs, change tracking, hash (no Qt, no GL)
#   net       decodes and validates frames (the only protobuf user), encodes replies
#   core      sessions, step gate, animator, configuration variables, host interface
#   web       browsers as lecture students: HTTP + WebSocket server and the page (Qt Network)
#   render    the OpenGL renderer (no Qt widgets, no world)
#   video     video files of rendered frames (FFmpeg: H.264/MP4, VP9/WebM)
#   input     camera and picking math
#   scene     world -> render scene sync, labels, SVG export, screenshot delivery
#   tools     picking, selection, edit mode, operator input
#   headless  the host without a display (EGL surfaceless)
#   ui        Qt widgets only: main window, outliner, panels, log, console
#   app       the `nubuck` process and the operator host's process
foreach(layer IN ITEMS world net core web render video input scene tools headless ui app)
  add_subdirectory(${layer})
endforeach()
