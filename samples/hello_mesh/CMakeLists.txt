# Builds inside the Nubuck tree or on its own against an installed Nubuck:
#   cmake -S samples/hello_mesh -B build-hello -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(hello_mesh LANGUAGES CXX)

if(NOT TARGET nubuck::client)
  find_package(Nubuck REQUIRED)
endif()

add_executable(hello_mesh main.cpp)
target_compile_features(hello_mesh PRIVATE cxx_std_20)
target_link_libraries(hello_mesh PRIVATE nubuck::client)
