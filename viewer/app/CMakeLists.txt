# nb_viewer_app: the viewer core (socket, sessions, models, animations) and the `nubuck`
# executable that runs it in the Qt event loop.
find_package(cppzmq REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Core Widgets)

add_library(nb_viewer_app STATIC
  animator.cpp animator.h
  config_variables.cpp config_variables.h
  step_gate.cpp step_gate.h
  viewer_core.cpp viewer_core.h viewer_host.h)
nubuck_set_defaults(nb_viewer_app)
target_link_libraries(nb_viewer_app PUBLIC nb_viewer_world PRIVATE nb_viewer_net cppzmq)

# Runs and restarts the operator host process (Qt Core).
add_library(nb_viewer_operator_process STATIC operator_host_process.cpp operator_host_process.h)
nubuck_set_defaults(nb_viewer_operator_process)
target_link_libraries(nb_viewer_operator_process PUBLIC nb_viewer_app Qt6::Core)

add_executable(nubuck main.cpp)
nubuck_set_defaults(nubuck)
target_compile_definitions(nubuck PRIVATE NUBUCK_VERSION="${PROJECT_VERSION}")
target_link_libraries(nubuck PRIVATE nb_viewer_app nb_viewer_operator_process nb_viewer_ui nb_viewer_headless Qt6::Core Qt6::Widgets)
install(TARGETS nubuck RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
