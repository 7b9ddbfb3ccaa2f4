# nb_viewer_world: the viewer's world and models (entities, graphs, change tracking,
# world hash, log, operators, panels). Plain C++ and GLM; no Qt, no GL, no protobuf.
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NUBUCK_GMP REQUIRED IMPORTED_TARGET gmp)

add_library(nb_viewer_world STATIC
  entity_properties.cpp
  exact_offset.cpp
  graph_diff_check.cpp
  log_model.cpp
  mesh_changes.cpp
  mesh_graph.cpp
  operator_registry.cpp
  panel_spec.cpp
  selection_report.cpp
  text_column.cpp
  world.cpp
  world_hash.cpp
  world_position.cpp
  world_types.cpp)
nubuck_set_defaults(nb_viewer_world)
target_include_directories(nb_viewer_world PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(nb_viewer_world PUBLIC glm::glm PRIVATE PkgConfig::NUBUCK_GMP)
