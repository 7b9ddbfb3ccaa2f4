# nb_viewer_web: browsers as lecture students (`--web PORT`): an HTTP + WebSocket server
# on its own thread that serves the page in page/ and the lecture as JSON, and follows its
# process's lecture like a native student.
find_package(Qt6 REQUIRED COMPONENTS Core Network WebSockets HttpServer)
find_package(cppzmq REQUIRED)
find_path(NUBUCK_THREE_JS_DIR build/three.min.js
  PATHS /usr/share/javascript/three
  NO_DEFAULT_PATH
  DOC "three.js as Debian's libjs-three installs it (build/three.min.js, examples/js/controls)")
if(NOT NUBUCK_THREE_JS_DIR)
  message(FATAL_ERROR "three.js not found: install Debian's libjs-three (./nubuck.sh deps)")
endif()

add_library(nb_viewer_web STATIC lecture_web_server.cpp lecture_web_server.h)
nubuck_set_defaults(nb_viewer_web)
target_compile_definitions(nb_viewer_web PRIVATE NUBUCK_THREE_JS_DIR="${NUBUCK_THREE_JS_DIR}")
target_link_libraries(nb_viewer_web
  PUBLIC nb_viewer_core
  PRIVATE nb_viewer_net cppzmq Qt6::Core Qt6::Network Qt6::WebSockets Qt6::HttpServer)
qt_add_resources(nb_viewer_web nubuck_web_page
  PREFIX /nubuck-web
  BASE page
  FILES page/index.html page/nubuck-web.js)
