# Debian packages through CPack (`./nubuck.sh package`, or `cpack -G DEB` in a build dir):
#   nubuck      the viewer, the operator host, nubuck-relay and nubuck-replay (component
#               runtime, the default of every install() without a component)
#   nubuck-dev  libnbclient's headers, static libraries, CMake package and pkg-config file
#               (component dev, see libnbclient/CMakeLists.txt)
# Both carry the project version; the runtime's dependencies come from dpkg-shlibdeps.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME nubuck)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VENDOR "The Nubuck developers")
set(NUBUCK_PACKAGE_MAINTAINER "The Nubuck developers <maintainers@nubuck.invalid>" CACHE STRING
    "The Maintainer field of the Debian packages (name <address>)")
set(CPACK_PACKAGE_CONTACT "${NUBUCK_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime dev)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME nubuck)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# What dpkg-shlibdeps cannot see: libepoxy opens the GL and EGL loaders at run time, and
# the browsers' page (--web) is served with Debian's three.js (viewer/web).
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libegl1, libgl1, libjs-three")
# Mesa renders where there is no GPU (and headless through EGL); the labels need a font.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "libgl1-mesa-dri, libegl-mesa0, fonts-dejavu-core")
string(CONCAT CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "Viewer for visualizing and animating geometric algorithms\n"
    "Nubuck shows geometric algorithms at work, in 3-D above all: an algorithm\n"
    "linked with libnbclient sends its meshes, graph diffs, animations and panels\n"
    "to the viewer nubuck and gets the user's input back as events. This package\n"
    "holds the viewer, its built-in operators, the lecture relay nubuck-relay and\n"
    "nubuck-replay.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME nubuck-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_ARCHITECTURE amd64)
# libnbclient is static: a program linking it links these too (NubuckConfig.cmake finds
# them again), and it needs a viewer to show anything.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "libprotobuf-dev, libzmq3-dev, cppzmq-dev, libgmp-dev, pkg-config")
set(CPACK_DEBIAN_DEV_PACKAGE_RECOMMENDS "nubuck (= ${PROJECT_VERSION}), cmake (>= 3.25)")
set(CPACK_DEBIAN_DEV_PACKAGE_SUGGESTS "libcgal-dev")  # for the opt-in nb/cgal/ adapters
string(CONCAT CPACK_COMPONENT_DEV_DESCRIPTION
    "Client library for the Nubuck viewer (development files)\n"
    "libnbclient lets a C++20 program show its meshes, steps, panels and\n"
    "animations in the Nubuck viewer; opt-in adapters mirror CGAL and LEDA\n"
    "structures. This package holds the headers, the static libraries, the CMake\n"
    "package (find_package(Nubuck)) and the pkg-config file nubuck-client.")

# Every package carries its copyright file, the changelog Debian wants of a native
# package (one entry per release, pointing to CHANGELOG.md) and CHANGELOG.md itself.
# SOURCE_DATE_EPOCH, where set, fixes the entry's date (reproducible packages).
string(TIMESTAMP changelog_date "%a, %d %b %Y %H:%M:%S +0000" UTC)
foreach(component runtime dev)
  set(package nubuck)
  if(component STREQUAL dev)
    set(package nubuck-dev)
  endif()
  set(changelog "${CMAKE_CURRENT_BINARY_DIR}/debian/${package}/changelog")
  file(WRITE "${changelog}"
    "${package} (${PROJECT_VERSION}) unstable; urgency=medium\n\n"
    "  * Nubuck ${PROJECT_VERSION}; what changed for users is in\n"
    "    /usr/share/doc/${package}/CHANGELOG.md.\n\n"
    " -- ${NUBUCK_PACKAGE_MAINTAINER}  ${changelog_date}\n")
  execute_process(COMMAND gzip -9 -n -f "${changelog}" RESULT_VARIABLE gzip_status)
  if(NOT gzip_status EQUAL 0)
    message(FATAL_ERROR "gzip failed on ${changelog}")
  endif()
  install(FILES "${PROJECT_SOURCE_DIR}/cmake/debian/copyright" "${changelog}.gz"
                "${PROJECT_SOURCE_DIR}/CHANGELOG.md"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/${package}" COMPONENT ${component})
endforeach()

# A manual page per program, made from its --help text at build time.
set(man_pages)
foreach(entry
    "nubuck|viewer for visualizing and animating geometric algorithms"
    "nubuck-operators|the viewer's built-in operators (started by nubuck)"
    "nubuck-relay|re-publish a Nubuck lecture to more students"
    "nubuck-replay|send a recorded client run to a Nubuck viewer again, or render it into a video")
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 program)
  list(GET entry 1 summary)
  if(NOT TARGET ${program})
    continue()
  endif()
  set(page "${CMAKE_CURRENT_BINARY_DIR}/man/${program}.1.gz")
  add_custom_command(OUTPUT "${page}"
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:${program}>" "-DNAME=${program}"
            "-DSUMMARY=${summary}" "-DVERSION=${PROJECT_VERSION}" "-DOUTPUT=${page}"
            -P "${PROJECT_SOURCE_DIR}/cmake/debian/help_to_man.cmake"
    DEPENDS ${program} "${PROJECT_SOURCE_DIR}/cmake/debian/help_to_man.cmake"
    COMMENT "Manual page of ${program}" VERBATIM)
  list(APPEND man_pages "${page}")
endforeach()
add_custom_target(nubuck_man_pages ALL DEPENDS ${man_pages})
install(FILES ${man_pages} DESTINATION "${CMAKE_INSTALL_MANDIR}/man1" COMPONENT runtime)

include(CPack)
