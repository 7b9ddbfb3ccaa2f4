# operators: the geometry library `nb_ops` (generators, CGAL algorithms, file formats;
# no libnbclient) and the operator host `nubuck-operators`, an ordinary libnbclient client
# that registers and runs the built-in operators. CGAL is confined to the two
# *_kernel_algorithms.cpp translation units.
find_package(CGAL REQUIRED)

add_library(nb_ops STATIC
  geometry/src/poly_mesh.cpp
  geometry/src/rational_text.cpp
  geometry/src/random_points.cpp
  geometry/src/platonic_solids.cpp
  geometry/src/mesh_io.cpp
  geometry/src/ply_reader.cpp
  geometry/src/exact_kernel_algorithms.cpp
  geometry/src/inexact_kernel_algorithms.cpp)
target_include_directories(nb_ops PUBLIC geometry/include)
# The pure-CGAL Voronoi cells are shared with the opt-in adapter headers (header only).
target_include_directories(nb_ops PRIVATE ${PROJECT_SOURCE_DIR}/libnbclient/include)
target_link_libraries(nb_ops PRIVATE CGAL::CGAL PUBLIC gmpxx gmp)
nubuck_set_defaults(nb_ops)
