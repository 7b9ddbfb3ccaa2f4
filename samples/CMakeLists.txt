# Samples: small programs that show how to use the client library. Each folder also
# builds on its own against an installed Nubuck (see its CMakeLists.txt).
add_subdirectory(hello_mesh)
if(NUBUCK_BUILD_OPERATORS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cgal_convex_hull/CMakeLists.txt")
  add_subdirectory(cgal_convex_hull)
endif()
