# Incremental 3-D Delaunay triangulation with exploding simplices, one step per point.
cmake_minimum_required(VERSION 3.25)
project(delaunay3_demo LANGUAGES CXX)

if(NOT TARGET nubuck::client)
  find_package(Nubuck REQUIRED)
endif()
find_package(CGAL REQUIRED)

add_executable(delaunay3_demo main.cpp)
target_compile_features(delaunay3_demo PRIVATE cxx_std_20)
target_link_libraries(delaunay3_demo PRIVATE nubuck::client CGAL::CGAL)
