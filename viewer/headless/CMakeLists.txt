# nb_viewer_headless: the ViewerHost of `nubuck --headless` (an EGL surfaceless context,
# screenshots without a display) and the offline videos of a recording and of the
# timeline's steps.
add_library(nb_viewer_headless STATIC
  headless_host.cpp headless_host.h
  history_video.cpp history_video.h
  recording_video.cpp recording_video.h)
nubuck_set_defaults(nb_viewer_headless)
target_link_libraries(nb_viewer_headless PUBLIC nb_viewer_scene nb_viewer_core nb_viewer_video)
