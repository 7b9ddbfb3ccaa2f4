# Geometry library tests: generators, exact/inexact CGAL algorithms on tiny and degenerate
# inputs, and file formats.
nubuck_add_gtest(nb_ops_test LABELS operators
  SOURCES rational_text_test.cpp random_points_test.cpp platonic_solids_test.cpp
          convex_hull_test.cpp delaunay_voronoi_test.cpp mesh_io_test.cpp
  LIBRARIES nb_ops)
