# nb_viewer_core: the viewer core (socket, sessions, models, animations, the step gate,
# configuration variables) and the ViewerHost interface its hosts implement. No Qt.
find_package(cppzmq REQUIRED)

add_library(nb_viewer_core STATIC
  animator.cpp animator.h
  config_variables.cpp config_variables.h
  graph_diff_inverse.cpp graph_diff_inverse.h
  history.cpp history.h
  lecture_guard.cpp lecture_guard.h
  lecture_keys.cpp lecture_keys.h
  lecture_publisher.cpp lecture_publisher.h
  lecture_student.cpp lecture_student.h
  lecture_trace.cpp lecture_trace.h
  recording_player.cpp recording_player.h
  step_gate.cpp step_gate.h
  viewer_core.cpp viewer_core.h viewer_host.h)
nubuck_set_defaults(nb_viewer_core)
target_link_libraries(nb_viewer_core PUBLIC nb_viewer_world PRIVATE nb_viewer_net cppzmq)
