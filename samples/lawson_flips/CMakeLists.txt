# The 2-D Delaunay triangulation by Lawson's edge flips, step by step, over the lifting map.
cmake_minimum_required(VERSION 3.25)
project(lawson_flips LANGUAGES CXX)

if(NOT TARGET nubuck::client)
  find_package(Nubuck REQUIRED)
endif()
find_package(CGAL REQUIRED)

add_executable(lawson_flips main.cpp)
target_compile_features(lawson_flips PRIVATE cxx_std_20)
target_link_libraries(lawson_flips PRIVATE nubuck::client CGAL::CGAL)
