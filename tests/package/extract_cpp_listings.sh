#!/usr/bin/env bash
# Writes every ```cpp block of a Markdown file to OUT/listing_<n>.cpp and a CMakeLists.txt
# that builds each .cpp of OUT (listings and whatever else is put there) as a program
# against an installed Nubuck (find_package) with -Wall -Wextra -Wpedantic -Werror.
# Fails when the file has no such block.
#   extract_cpp_listings.sh <file.md> <out dir>
set -euo pipefail
markdown=$1
out=$2
mkdir -p "$out"
awk -v out="$out" '
  /^```cpp[[:space:]]*$/ { n++; file = sprintf("%s/listing_%d.cpp", out, n); inside = 1; next }
  /^```/ && inside { inside = 0; close(file); next }
  inside { print > file }
  END { if (n == 0) exit 3 }
' "$markdown" || { echo "no \`\`\`cpp listing in $markdown"; exit 1; }
cat >"$out/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(nubuck_listings CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(Nubuck REQUIRED)
file(GLOB listings CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(listing IN LISTS listings)
  get_filename_component(name "${listing}" NAME_WE)
  add_executable(${name} "${listing}")
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(${name} PRIVATE nubuck::client)
endforeach()
CMAKE
echo "$(ls "$out"/listing_*.cpp | wc -l) listings from $markdown"
