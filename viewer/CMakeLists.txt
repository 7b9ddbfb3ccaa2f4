# The viewer `nubuck`. Layers (see ARCHITECTURE.md): world (no Qt widgets, no GL),
# net (decode + validate, the only place that sees protobuf), render (GL, no Qt
# widgets), input (camera, picking), ui (Qt widgets), app (process, event loop, main).
# Each folder builds one static library; app links them into the executable.
foreach(layer IN ITEMS world net render input ui app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()
