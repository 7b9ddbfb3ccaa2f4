# The test suite. Each folder holds one component's tests and labels them with its name
# (client, viewer, render, gui, operators, integration, robustness, package, bench), so
# `ctest -L <label>` runs one part on its own.
set(NUBUCK_TEST_DIRS support client adapters viewer render gui operators integration samples robustness package bench fuzz)
foreach(dir IN LISTS NUBUCK_TEST_DIRS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
