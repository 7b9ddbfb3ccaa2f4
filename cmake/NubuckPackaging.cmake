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
# Mesa renders where there is no GPU (and headless through EGL); the labels need a font.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "libgl1-mesa-dri, libegl-mesa0, fonts-dejavu-core")
string(CONCAT CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "Viewer for visualizing and animating geometric algorithms\n"
    "Nubuck shows geometric algorithms at work, in 3-D above all: an algorithm linked\n"
    "with libnbclient sends its meshes, graph diffs, animations and panels to the viewer\n"
    "nubuck and gets the user's input back as events. This package holds the viewer, its\n"
    "built-in operators, the lecture relay nubuck-relay and nubuck-replay.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME nubuck-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_ARCHITECTURE amd64)
# libnbclient is static: a program linking it links these too (NubuckConfig.cmake finds
# them again), and it needs a viewer to show anything.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "libprotobuf-dev, libzmq3-dev, cppzmq-dev, libgmp-dev, pkg-config")
set(CPACK_DEBIAN_DEV_PACKAGE_RECOMMENDS "nubuck (= ${PROJECT_VERSION}), cmake (>= 3.25)")
string(CONCAT CPACK_COMPONENT_DEV_DESCRIPTION
    "Client library for the Nubuck viewer (development files)\n"
    "libnbclient lets a C++20 program show its meshes, steps, panels and animations in the\n"
    "Nubuck viewer; opt-in adapters mirror CGAL and LEDA structures. This package holds\n"
    "the headers, the static libraries, the CMake package (find_package(Nubuck)) and the\n"
    "pkg-config file nubuck-client.")

# Every package carries its copyright file and the changelog, where Debian wants them.
foreach(component runtime dev)
  set(package nubuck)
  if(component STREQUAL dev)
    set(package nubuck-dev)
  endif()
  install(FILES "${PROJECT_SOURCE_DIR}/cmake/debian/copyright"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/${package}" COMPONENT ${component})
endforeach()

include(CPack)
