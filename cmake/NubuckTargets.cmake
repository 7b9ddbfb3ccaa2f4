# Helpers shared by every target of the project. Targets only; no global flags.

set(NUBUCK_SANITIZE "" CACHE STRING "Sanitizers for every project target, e.g. address;undefined")

# nubuck_set_defaults(<target>): language level and the project's one warning set.
function(nubuck_set_defaults target)
  target_compile_features(${target} PRIVATE cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
      -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough)
    if(NUBUCK_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
  if(NUBUCK_SANITIZE)
    list(JOIN NUBUCK_SANITIZE "," sanitizers)
    target_compile_options(${target} PRIVATE -fsanitize=${sanitizers} -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=${sanitizers})
    # A program that links a sanitized static library of this tree needs the runtime
    # too, even when it is built like a user's project (the samples).
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "STATIC_LIBRARY")
      target_link_options(${target} INTERFACE $<BUILD_INTERFACE:-fsanitize=${sanitizers}>)
    endif()
  endif()
endfunction()

# Every executable lands in one folder, so tests and the viewer find each other.
set(NUBUCK_BIN_DIR "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${NUBUCK_BIN_DIR}")

# The environment every test runs in: private caches and runtime dir, no disk shader
# caches (Mesa and Qt), so tests neither share state nor write to $HOME.
set(NUBUCK_TEST_ENVIRONMENT
  "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-home/cache"
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/test-home/runtime"
  "MESA_SHADER_CACHE_DISABLE=true"
  "QT_DISABLE_SHADER_DISK_CACHE=1"
  "NUBUCK_VIEWER_BINARY=${NUBUCK_BIN_DIR}/nubuck"
  "NUBUCK_OPERATORS_BINARY=${NUBUCK_BIN_DIR}/nubuck-operators"
  "NUBUCK_BIN_DIR=${NUBUCK_BIN_DIR}"
  "NUBUCK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "NUBUCK_BINARY_DIR=${PROJECT_BINARY_DIR}")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/test-home/cache")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/test-home/runtime")
file(CHMOD "${CMAKE_BINARY_DIR}/test-home/runtime" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# nubuck_add_gtest(<target> LABELS <label>... SOURCES <file>... LIBRARIES <lib>...
#                  [TIMEOUT <secs>] [ENVIRONMENT <VAR=value>...])
# Builds a GoogleTest executable and registers its tests with CTest. Discovery runs at
# test time (PRE_TEST), so a test main that needs a display never runs at build time.
function(nubuck_add_gtest target)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;SOURCES;LIBRARIES;ENVIRONMENT" ${ARGN})
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(${target} ${ARG_SOURCES})
  nubuck_set_defaults(${target})
  target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gmock)
  if(NOT ARG_LIBRARIES MATCHES "gtest_main")
    target_link_libraries(${target} PRIVATE GTest::gtest_main)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  # gtest_discover_tests passes PROPERTIES on unquoted, so list values (several labels,
  # several environment variables) would be split apart. Instead a small script, run by
  # CTest after discovery, sets the properties on every discovered test.
  gtest_discover_tests(${target}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 60
    TEST_LIST ${target}_TESTS)
  set(environment ${NUBUCK_TEST_ENVIRONMENT} ${ARG_ENVIRONMENT})
  set(properties_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_properties.cmake")
  file(WRITE "${properties_file}"
    "foreach(test IN LISTS ${target}_TESTS)\n"
    "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${ARG_LABELS}\"\n"
    "    TIMEOUT ${ARG_TIMEOUT} ENVIRONMENT \"${environment}\")\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${properties_file}")
endfunction()

# nubuck_add_test(<name> COMMAND <cmd>... LABELS <label>... [TIMEOUT <secs>]
#                 [ENVIRONMENT <VAR=value>...])
# A plain CTest test (scripts, whole programs) with the project's test environment.
function(nubuck_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "COMMAND;LABELS;ENVIRONMENT" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_test(NAME ${name} COMMAND ${ARG_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "${NUBUCK_TEST_ENVIRONMENT};${ARG_ENVIRONMENT}")
endfunction()
