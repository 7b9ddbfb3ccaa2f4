# The test suite. Each folder holds one component's tests and labels them with its name
# (client, viewer, render, gui, operators, integration, classroom, timeline, robustness,
# samples, package, docs, bench), so
# `ctest -L <label>` runs one part on its own. Folders whose component is not built
# (NUBUCK_BUILD_VIEWER / NUBUCK_BUILD_OPERATORS off) are left out.
set(NUBUCK_TEST_DIRS support client)
if(NUBUCK_BUILD_OPERATORS)
  list(APPEND NUBUCK_TEST_DIRS adapters operators)
endif()
if(NUBUCK_BUILD_VIEWER)
  list(APPEND NUBUCK_TEST_DIRS viewer render gui integration timeline classroom robustness fuzz package)
  if(NUBUCK_BUILD_SAMPLES AND NUBUCK_BUILD_OPERATORS)
    list(APPEND NUBUCK_TEST_DIRS samples)
  endif()
  if(NUBUCK_BUILD_BENCH)
    list(APPEND NUBUCK_TEST_DIRS bench)
  endif()
endif()
if(NUBUCK_BUILD_DOCS AND NUBUCK_BUILD_VIEWER)
  list(APPEND NUBUCK_TEST_DIRS docs)
endif()
foreach(dir IN LISTS NUBUCK_TEST_DIRS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
