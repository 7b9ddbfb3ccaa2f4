# `docs`: the API reference and the guide render without a Doxygen warning, and every C++
# listing of the guide (docs/*.md) compiles with -Werror and, where marked `run`, runs
# against a headless viewer. Each check is also shown a broken variant it must refuse.
include(guide_listings.cmake)

nubuck_doxygen_command(reference_command "${CMAKE_CURRENT_BINARY_DIR}/reference")
nubuck_add_test(docs_reference COMMAND ${reference_command} LABELS docs TIMEOUT 300)

nubuck_doxygen_command(undocumented_command "${CMAKE_CURRENT_BINARY_DIR}/undocumented"
  "-DNUBUCK_DOCS_INPUT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/undocumented.h"
  -DEXPECT_UNDOCUMENTED=ON)
nubuck_add_test(docs_reference_rejects_undocumented COMMAND ${undocumented_command}
  LABELS docs)

# Every page of the guide, including pages added later (hence the glob).
file(GLOB guide_pages CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/*.md")
# An edited page is extracted again (at the next build, or in the listing's own test).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${guide_pages}
  "${CMAKE_CURRENT_SOURCE_DIR}/fixtures/broken_listings.md")
set(listing_dir "${CMAKE_CURRENT_BINARY_DIR}/listings")
file(MAKE_DIRECTORY "${listing_dir}")
# A list argument would be split into several; the script splits at "|".
list(JOIN guide_pages "|" guide_page_arg)
nubuck_add_test(docs_guide_listings_marked
  COMMAND "${CMAKE_COMMAND}" "-DPAGES=${guide_page_arg}" "-DWORK_DIR=${listing_dir}/check"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_listings.cmake"
  LABELS docs)
nubuck_add_test(docs_guide_listings_rejects_unmarked
  COMMAND "${CMAKE_COMMAND}" "-DPAGES=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/broken_listings.md"
          "-DWORK_DIR=${listing_dir}/check-fixture" -DEXPECT_PROBLEM=ON
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_listings.cmake"
  LABELS docs)

find_package(CGAL QUIET)
# nubuck_add_listing(<name> <flags> <source>): a target that builds the listing like a
# user's program (libnbclient, the project's warnings, -Werror) and a test that builds it
# and, with the flag `run`, runs it. Listings build only in their test: the build tree is
# shared, so the tests that build hold one resource lock.
function(nubuck_add_listing name flags source)
  add_executable(${name} EXCLUDE_FROM_ALL "${source}")
  nubuck_set_defaults(${name})
  target_compile_options(${name} PRIVATE -Werror)
  target_link_libraries(${name} PRIVATE nbclient)
  if("cgal" IN_LIST flags)
    target_link_libraries(${name} PRIVATE CGAL::CGAL)
  endif()
  if("leda" IN_LIST flags)
    target_include_directories(${name} PRIVATE ${NUBUCK_LEDA_INCLUDE_DIR})
    target_link_libraries(${name} PRIVATE ${NUBUCK_LEDA_LIBRARY})
  endif()
  set(run_arguments)
  if("run" IN_LIST flags)
    set(run_arguments --run "${NUBUCK_BIN_DIR}/nubuck")
  endif()
  nubuck_add_test(${name}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_listing.sh" "${PROJECT_BINARY_DIR}" ${name}
            ${run_arguments}
    LABELS docs TIMEOUT 300)
  set_tests_properties(${name} PROPERTIES RESOURCE_LOCK nubuck_build_tree)
endfunction()

foreach(page IN LISTS guide_pages)
  nubuck_guide_listings("${page}" "${listing_dir}" names flags problems)
  foreach(entry IN LISTS flags)
    string(REGEX REPLACE ":.*" "" name "${entry}")
    string(REGEX REPLACE "^[^:]*:" "" listing_flags "${entry}")
    string(REPLACE "," ";" listing_flags "${listing_flags}")
    if("cgal" IN_LIST listing_flags AND NOT CGAL_FOUND)
      message(STATUS "CGAL not found: the guide's listing ${name} is not compiled")
      continue()
    endif()
    if("leda" IN_LIST listing_flags AND NOT NUBUCK_LEDA_INCLUDE_DIR)
      message(STATUS "LEDA not found: the guide's listing ${name} is not compiled")
      continue()
    endif()
    nubuck_add_listing(docs_listing_${name} "${listing_flags}" "${listing_dir}/${name}.cpp")
  endforeach()
endforeach()

# The compile test itself must fail on a listing that does not compile.
nubuck_guide_listings("${CMAKE_CURRENT_SOURCE_DIR}/fixtures/broken_listings.md"
  "${listing_dir}" names flags problems)
nubuck_add_listing(docs_fixture_broken "" "${listing_dir}/docs_fixture_broken.cpp")
set_tests_properties(docs_fixture_broken PROPERTIES
  PASS_REGULAR_EXPRESSION "has no member named[^\n]*vertexCoutn")
