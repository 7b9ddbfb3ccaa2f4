# The timeline (label `timeline`): the viewer's history of steps, shown again exactly.
nubuck_add_gtest(nb_timeline_history_test LABELS timeline
  SOURCES history_test.cpp
  LIBRARIES nb_viewer_core nb_test_support)
add_dependencies(nb_timeline_history_test delaunay3_demo)
