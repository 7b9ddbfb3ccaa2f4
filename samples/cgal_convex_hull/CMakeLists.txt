# Builds inside the Nubuck tree or on its own against an installed Nubuck.
cmake_minimum_required(VERSION 3.25)
project(cgal_convex_hull LANGUAGES CXX)

if(NOT TARGET nubuck::client)
  find_package(Nubuck REQUIRED)
endif()
find_package(CGAL REQUIRED)

add_executable(cgal_convex_hull main.cpp)
target_compile_features(cgal_convex_hull PRIVATE cxx_std_20)
target_link_libraries(cgal_convex_hull PRIVATE nubuck::client CGAL::CGAL)
