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


# The operator host: operators and their lifecycle on top of libnbclient (no CGAL here).
if(NOT TARGET nbclient)
  message(STATUS "libnbclient is not in this tree: the operator host is not built")
  return()
endif()
add_library(nb_operator_host STATIC
  host/src/builtin_operator.cpp
  host/src/edit_operators.cpp
  host/src/file_operators.cpp
  host/src/generator_operators.cpp
  host/src/graph_conversion.cpp
  host/src/graph_editing.cpp
  host/src/mesh_operators.cpp
  host/src/operator_host.cpp
  host/src/own_mesh_editor.cpp
  host/src/operator_paths.cpp)
target_include_directories(nb_operator_host PUBLIC host/include PRIVATE host/src)
target_link_libraries(nb_operator_host PUBLIC nb_ops nbclient)
nubuck_set_defaults(nb_operator_host)

add_executable(nubuck-operators host/src/main.cpp)
target_link_libraries(nubuck-operators PRIVATE nb_operator_host)
nubuck_set_defaults(nubuck-operators)
install(TARGETS nubuck-operators RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
