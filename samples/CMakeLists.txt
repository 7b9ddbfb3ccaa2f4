# Samples: small programs that show how to use the client library. Each folder also
# builds on its own against an installed Nubuck (see its CMakeLists.txt).
add_subdirectory(hello_mesh)
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_subdirectory(cgal_convex_hull)
  add_subdirectory(vdh_demo)
  add_subdirectory(delaunay3_demo)
  add_subdirectory(preparata_hong)
  add_subdirectory(lawson_flips)
endif()
