# Geometry library tests: generators, exact/inexact CGAL algorithms on tiny and degenerate
# inputs, and file formats.
nubuck_add_gtest(nb_ops_test LABELS operators
  SOURCES rational_text_test.cpp random_points_test.cpp platonic_solids_test.cpp
          convex_hull_test.cpp delaunay_voronoi_test.cpp mesh_io_test.cpp
  LIBRARIES nb_ops)

# The operator host and the operators' paths (need libnbclient).
if(TARGET nb_operator_host)
  find_package(cppzmq REQUIRED)
  nubuck_add_gtest(nb_operator_host_test LABELS operators
    SOURCES operator_paths_test.cpp graph_editing_test.cpp operator_host_test.cpp fake_viewer.cpp
    LIBRARIES nb_operator_host nb_proto cppzmq)
  # The lifecycle test adds its own operator through the host's operator interface.
  target_include_directories(nb_operator_host_test PRIVATE ${PROJECT_SOURCE_DIR}/operators/host/src)
  add_dependencies(nb_operator_host_test nubuck-operators)
endif()
