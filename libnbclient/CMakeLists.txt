# libnbclient: the client library algorithms link to talk to a Nubuck viewer (README.md).
# Public headers (include/nb/) use only the standard library; protobuf, ZeroMQ and GMP
# are private dependencies (tests/client checks that no public header pulls them in).
# GLOBAL: nbclient is static, so consumers in other directories link these too.
find_package(cppzmq REQUIRED GLOBAL)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET GLOBAL gmp)

add_library(nbclient STATIC
  src/animation.cpp
  src/color.cpp
  src/error.cpp
  src/graph.cpp
  src/graph_attributes.cpp
  src/graph_try_calls.cpp
  src/graph_decoder.cpp
  src/graph_delta.cpp
  src/graph_encoder.cpp
  src/io_thread.cpp
  src/log_stream.cpp
  src/message_decoder.cpp
  src/message_encoder.cpp
  src/panel.cpp
  src/properties.cpp
  src/rational.cpp
  src/recording_file.cpp
  src/session.cpp
  src/session_core.cpp
  src/session_events.cpp
  src/session_replay.cpp
  src/session_state.cpp
  src/testing.cpp
  src/viewer_launcher.cpp)
add_library(nubuck::client ALIAS nbclient)
nubuck_set_defaults(nbclient)
set_target_properties(nbclient PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME client
  OUTPUT_NAME nbclient)
target_compile_features(nbclient PUBLIC cxx_std_20)
target_include_directories(nbclient
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
         "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(nbclient PRIVATE nb_proto cppzmq PkgConfig::GMP Threads::Threads)

# nubuck-replay: sends a recording to a viewer again (nb/recording.h).
add_executable(nubuck-replay tools/nubuck_replay.cpp)
nubuck_set_defaults(nubuck-replay)
target_link_libraries(nubuck-replay PRIVATE nbclient)
install(TARGETS nubuck-replay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})


# --- install: find_package(Nubuck) gives nubuck::client ------------------------------
# nbclient is static, so its private dependencies become link-only entries of the
# exported target: nb_proto is exported with it, the rest are found again by the config.
include(CMakePackageConfigHelpers)
# Everything a client's build needs is the component `dev` (the package nubuck-dev).
install(TARGETS nbclient nb_proto EXPORT NubuckTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/nb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
  PATTERN "README.md" EXCLUDE)
install(EXPORT NubuckTargets NAMESPACE nubuck::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Nubuck COMPONENT dev)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/NubuckConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/NubuckConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Nubuck)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/NubuckConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/NubuckConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/NubuckConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Nubuck COMPONENT dev)

# pkg-config: static linking needs the private libraries too.
configure_file(nubuck-client.pc.in "${CMAKE_CURRENT_BINARY_DIR}/nubuck-client.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/nubuck-client.pc"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
