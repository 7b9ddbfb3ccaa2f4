# The Voronoi / Delaunay / lifted-hull demo that `./nubuck.sh run` shows.
cmake_minimum_required(VERSION 3.25)
project(vdh_demo LANGUAGES CXX)

if(NOT TARGET nubuck::client)
  find_package(Nubuck REQUIRED)
endif()
find_package(CGAL REQUIRED)

add_executable(vdh_demo main.cpp)
target_compile_features(vdh_demo PRIVATE cxx_std_20)
target_link_libraries(vdh_demo PRIVATE nubuck::client CGAL::CGAL)
