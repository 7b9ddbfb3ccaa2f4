# The `nubuck` executable (options, event loop, host selection: window or headless) and
# nb_viewer_operator_process, which starts the operator host process and restarts it when
# it dies.
find_package(Qt6 REQUIRED COMPONENTS Core Widgets)
find_package(cppzmq REQUIRED)

add_library(nb_viewer_operator_process STATIC operator_host_process.cpp operator_host_process.h)
nubuck_set_defaults(nb_viewer_operator_process)
target_link_libraries(nb_viewer_operator_process PUBLIC nb_viewer_core Qt6::Core)

add_executable(nubuck main.cpp)
nubuck_set_defaults(nubuck)
target_compile_definitions(nubuck PRIVATE NUBUCK_VERSION="${PROJECT_VERSION}")
target_link_libraries(nubuck PRIVATE nb_viewer_core nb_viewer_operator_process nb_viewer_ui nb_viewer_headless nb_viewer_web Qt6::Core Qt6::Widgets)
install(TARGETS nubuck RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# nubuck-relay: re-publishes a lecture (ZeroMQ's proxy between an XSUB and an XPUB) and
# keeps a copy of the world for its late joiners' snapshots; Qt only for browsers (--web).
add_executable(nubuck-relay relay_main.cpp)
nubuck_set_defaults(nubuck-relay)
target_link_libraries(nubuck-relay PRIVATE nb_viewer_core nb_viewer_net nb_viewer_web cppzmq Qt6::Core)
install(TARGETS nubuck-relay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
