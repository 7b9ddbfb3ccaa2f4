# Runs Doxygen on the API reference and the guide with warnings as errors:
#   cmake -DDOXYGEN=<doxygen> -DDOXYFILE_IN=<docs/Doxyfile.in> -DPROJECT_SOURCE_DIR=<src>
#         -DPROJECT_VERSION=<x.y.z> -DPROJECT_DESCRIPTION=<text> -DNUBUCK_DOCS_OUTPUT=<dir>
#         [-DNUBUCK_DOCS_INPUT=<files and folders>] [-DEXPECT_UNDOCUMENTED=ON]
#         -P run_doxygen.cmake
# Fails on any Doxygen warning (an undocumented public symbol, a broken reference). With
# EXPECT_UNDOCUMENTED it checks the check instead: the run must fail and name an
# undocumented symbol.
cmake_minimum_required(VERSION 3.25)
foreach(var DOXYGEN DOXYFILE_IN PROJECT_SOURCE_DIR PROJECT_VERSION NUBUCK_DOCS_OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_doxygen.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT NUBUCK_DOCS_INPUT)
  set(NUBUCK_DOCS_INPUT "${PROJECT_SOURCE_DIR}/docs \\
                         ${PROJECT_SOURCE_DIR}/proto/PROTOCOL.md \\
                         ${PROJECT_SOURCE_DIR}/CHANGELOG.md \\
                         ${PROJECT_SOURCE_DIR}/libnbclient/include/nb")
endif()
find_program(NUBUCK_DOT dot)
if(NUBUCK_DOT)
  set(NUBUCK_DOCS_HAVE_DOT YES)
else()
  set(NUBUCK_DOCS_HAVE_DOT NO)
endif()

file(REMOVE_RECURSE "${NUBUCK_DOCS_OUTPUT}/html")
file(MAKE_DIRECTORY "${NUBUCK_DOCS_OUTPUT}")
configure_file("${DOXYFILE_IN}" "${NUBUCK_DOCS_OUTPUT}/Doxyfile" @ONLY)
execute_process(COMMAND "${DOXYGEN}" "${NUBUCK_DOCS_OUTPUT}/Doxyfile"
  WORKING_DIRECTORY "${NUBUCK_DOCS_OUTPUT}"
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE warnings)

if(EXPECT_UNDOCUMENTED)
  if(status EQUAL 0 OR NOT warnings MATCHES "is not documented")
    message(FATAL_ERROR "Doxygen accepted an undocumented symbol (status ${status}):\n${warnings}")
  endif()
  message(STATUS "Doxygen refused the undocumented symbol, as it should:\n${warnings}")
  return()
endif()
if(NOT status EQUAL 0 OR NOT warnings STREQUAL "")
  message(FATAL_ERROR "Doxygen failed (status ${status}); fix every warning:\n${warnings}")
endif()
set(index "${NUBUCK_DOCS_OUTPUT}/html/index.html")
if(NOT EXISTS "${index}")
  message(FATAL_ERROR "Doxygen wrote no ${index}")
endif()
file(READ "${index}" html)
if(NOT html MATCHES "${PROJECT_VERSION}")
  message(FATAL_ERROR "${index} does not show the project version ${PROJECT_VERSION}")
endif()
message(STATUS "API reference and guide: ${index}")
