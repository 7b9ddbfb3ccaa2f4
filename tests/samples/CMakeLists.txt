# The samples run against a real viewer (label `integration`).
find_package(Qt6 REQUIRED COMPONENTS Gui Svg)
nubuck_add_gtest(samples_test
  SOURCES samples_test.cpp
  LIBRARIES nb_test_support nbclient Qt6::Gui Qt6::Svg
  LABELS integration
  TIMEOUT 300)
add_dependencies(samples_test nubuck hello_mesh cgal_convex_hull vdh_demo delaunay3_demo)
