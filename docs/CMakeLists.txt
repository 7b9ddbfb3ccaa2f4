# The API reference (libnbclient/include/nb/) and the user guide (docs/*.md), rendered by
# Doxygen into NUBUCK_DOCS_DIR: `cmake --build build/ci --target docs`, or
# `./nubuck.sh docs`. Any Doxygen warning fails the target (docs/run_doxygen.cmake);
# tests/docs runs the same build as a test and compiles every listing of the guide.
find_program(NUBUCK_DOXYGEN doxygen)
if(NOT NUBUCK_DOXYGEN)
  message(FATAL_ERROR "doxygen not found: install it (./nubuck.sh deps) or configure with "
                      "-DNUBUCK_BUILD_DOCS=OFF")
endif()
set(NUBUCK_DOCS_DIR "${PROJECT_SOURCE_DIR}/build/docs" CACHE PATH
    "Where the docs target writes the HTML reference and guide (html/index.html)")

# nubuck_doxygen_command(<var> <output dir> [extra -D arguments...]): the command line that
# renders the docs into <output dir>, shared by the target and the tests.
function(nubuck_doxygen_command var output)
  set(${var} "${CMAKE_COMMAND}" "-DDOXYGEN=${NUBUCK_DOXYGEN}"
      "-DDOXYFILE_IN=${PROJECT_SOURCE_DIR}/docs/Doxyfile.in"
      "-DPROJECT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DPROJECT_VERSION=${PROJECT_VERSION}"
      "-DPROJECT_DESCRIPTION=${PROJECT_DESCRIPTION}" "-DNUBUCK_DOCS_OUTPUT=${output}"
      ${ARGN} -P "${PROJECT_SOURCE_DIR}/docs/run_doxygen.cmake" PARENT_SCOPE)
endfunction()

nubuck_doxygen_command(docs_command "${NUBUCK_DOCS_DIR}")
add_custom_target(docs COMMAND ${docs_command} VERBATIM
  COMMENT "Rendering the API reference and the guide into ${NUBUCK_DOCS_DIR}/html")
