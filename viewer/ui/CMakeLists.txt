# nb_viewer_ui: Qt widgets only. The render view, outliner, inspector and log; the main
# window (a ViewerHost) with its menus, its operator panel (widget events through the
# core), its step controls (answers to step checkpoints), its timeline (the history's
# steps) and its video export (rendered offline by nb_viewer_headless), its console
# (configuration variables) and the core's event pump.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets)

add_library(nb_viewer_ui STATIC
  console_widget.cpp console_widget.h
  core_event_pump.cpp core_event_pump.h
  inspector.cpp inspector.h
  placement_fields.cpp placement_fields.h
  log_widget.cpp log_widget.h
  file_dialogs.cpp file_dialogs.h
  file_menu.cpp file_menu.h
  main_window.cpp main_window.h
  operator_panel.cpp operator_panel.h
  outliner.cpp outliner.h
  recent_files.cpp recent_files.h
  render_view.cpp render_view.h
  status_progress.cpp status_progress.h
  step_controls.cpp step_controls.h
  timeline_bar.cpp timeline_bar.h
  timeline_strip.cpp timeline_strip.h
  video_export.cpp video_export.h
  video_export_dialog.cpp video_export_dialog.h)
nubuck_set_defaults(nb_viewer_ui)
set_target_properties(nb_viewer_ui PROPERTIES AUTOMOC ON)
target_link_libraries(nb_viewer_ui
  PUBLIC nb_viewer_scene nb_viewer_tools nb_viewer_core nb_viewer_headless Qt6::Widgets
    Qt6::OpenGLWidgets
  PRIVATE Qt6::OpenGL)

# Sanitizer builds: the programs that draw through GLX (everything that links this
# library) keep Mesa's DRI driver loaded until the leak check; see
# cmake/keep_mesa_driver_loaded.cpp and tests/lsan.supp.
if(NUBUCK_SANITIZE MATCHES "address")
  find_file(NUBUCK_MESA_DRI_DRIVER swrast_dri.so
    PATHS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri" /usr/lib/dri NO_DEFAULT_PATH)
  if(NUBUCK_MESA_DRI_DRIVER)
    target_sources(nb_viewer_ui INTERFACE "${PROJECT_SOURCE_DIR}/cmake/keep_mesa_driver_loaded.cpp")
    target_compile_definitions(nb_viewer_ui INTERFACE
      "NB_MESA_DRI_DRIVER=\"${NUBUCK_MESA_DRI_DRIVER}\"")
    target_link_libraries(nb_viewer_ui INTERFACE ${CMAKE_DL_LIBS})
  endif()
endif()
