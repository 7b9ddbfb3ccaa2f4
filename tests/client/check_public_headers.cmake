# Checks that every public header of libnbclient pulls in only the standard library and
# nb/ headers (no protobuf, ZeroMQ, GMP, ...): each header is preprocessed alone with
# only its own include directory, and every file the compiler opens must be an nb/
# header or come from the compiler's system directories without being a known
# third-party header. A deliberately bad header must fail the same check, so the check
# itself is tested. (That each header also compiles alone is checked by the build: the
# nbclient_headers_alone target compiles one translation unit per header.)
#   cmake -DCXX=<compiler> -DINCLUDE_DIR=<libnbclient/include> -DWORK_DIR=<dir> -P this
cmake_minimum_required(VERSION 3.25)

set(third_party "google/protobuf" "zmq" "gmp" "mpfr" "CGAL" "boost" "Qt" "glm" "nubuck/v1")

# check_header(<header> <result-var> <message-var>)
function(check_header header result message)
  file(WRITE "${WORK_DIR}/one_header.cpp" "#include \"${header}\"\n")
  execute_process(
    COMMAND "${CXX}" -std=c++20 -E -H -I "${INCLUDE_DIR}" -I "${WORK_DIR}/bad"
            "${WORK_DIR}/one_header.cpp"
    RESULT_VARIABLE status ERROR_VARIABLE trace OUTPUT_QUIET)
  if(NOT status EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
    set(${message} "${header} does not preprocess on its own:\n${trace}" PARENT_SCOPE)
    return()
  endif()
  string(REPLACE "\n" ";" lines "${trace}")
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^\\.+ (.*)$")
      continue()
    endif()
    set(path "${CMAKE_MATCH_1}")
    file(REAL_PATH "${path}" real)
    string(FIND "${real}" "${INCLUDE_DIR}/nb/" inNb)
    if(inNb EQUAL 0 AND NOT real MATCHES "/nb/(cgal|leda)/")
      continue()
    endif()
    foreach(bad IN LISTS third_party)
      if(real MATCHES "/${bad}")
        set(${result} FALSE PARENT_SCOPE)
        set(${message} "${header} pulls in a third-party header: ${real}" PARENT_SCOPE)
        return()
      endif()
    endforeach()
    if(NOT real MATCHES "^/usr/(include|lib)/")
      set(${result} FALSE PARENT_SCOPE)
      set(${message} "${header} includes ${real}, which is neither nb/ nor the standard library"
          PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${result} TRUE PARENT_SCOPE)
endfunction()

file(REAL_PATH "${INCLUDE_DIR}" INCLUDE_DIR)
file(MAKE_DIRECTORY "${WORK_DIR}/bad")
# The adapter headers (nb/cgal, nb/leda) include their libraries by design.
file(GLOB headers RELATIVE "${INCLUDE_DIR}" "${INCLUDE_DIR}/nb/*.h")
list(LENGTH headers count)
if(count LESS 10)
  message(FATAL_ERROR "found only ${count} public headers under ${INCLUDE_DIR}/nb")
endif()
foreach(header IN LISTS headers)
  check_header("${header}" ok why)
  if(NOT ok)
    message(FATAL_ERROR "${why}")
  endif()
endforeach()

# No public header defines a macro: a user's code sees only what it includes by name
# (include guards are `#pragma once`).
# defines_macro(<file> <result-var>)
function(defines_macro file result)
  file(STRINGS "${file}" defines REGEX "^[ \t]*#[ \t]*define[ \t]")
  if(defines)
    set(${result} TRUE PARENT_SCOPE)
  else()
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
file(GLOB_RECURSE all_headers "${INCLUDE_DIR}/nb/*.h")
foreach(header IN LISTS all_headers)
  defines_macro("${header}" leaks)
  if(leaks)
    message(FATAL_ERROR "${header} defines a macro; public headers must not leak macros")
  endif()
endforeach()
file(WRITE "${WORK_DIR}/bad/macro.h" "#pragma once\n  #  define NB_LEAK(x) x\n")
defines_macro("${WORK_DIR}/bad/macro.h" leaks)
if(NOT leaks)
  message(FATAL_ERROR "the macro check accepted a header that defines NB_LEAK")
endif()

# The check must catch a header that includes ZeroMQ.
file(WRITE "${WORK_DIR}/bad/leaky.h" "#pragma once\n#include <zmq.h>\n#include <vector>\n")
check_header("leaky.h" ok why)
if(ok)
  message(FATAL_ERROR "the header check accepted a header that includes <zmq.h>")
endif()
message(STATUS "${count} public headers checked: standard library and nb/ only")
