# nb_viewer_headless: the ViewerHost of `nubuck --headless` (an EGL surfaceless context,
# screenshots without a display) and the offline video of a recording.
add_library(nb_viewer_headless STATIC
  headless_host.cpp headless_host.h
  recording_video.cpp recording_video.h)
nubuck_set_defaults(nb_viewer_headless)
target_link_libraries(nb_viewer_headless PUBLIC nb_viewer_scene nb_viewer_core nb_viewer_video)
