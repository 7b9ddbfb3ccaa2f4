# The merge step of Preparata and Hong's 3-D convex hull, step by step, on two convex
# polyhedra (by default O'Rourke's wedge and box, wedge.geom and box.geom here).
cmake_minimum_required(VERSION 3.25)
project(preparata_hong LANGUAGES CXX)

if(NOT TARGET nubuck::client)
  find_package(Nubuck REQUIRED)
endif()
find_package(CGAL REQUIRED)

# One translation unit: the CGAL code lives in headers included by main.cpp.
add_executable(preparata_hong main.cpp)
target_compile_features(preparata_hong PRIVATE cxx_std_20)
target_compile_definitions(preparata_hong
  PRIVATE PREPARATA_HONG_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(preparata_hong PRIVATE nubuck::client CGAL::CGAL)
