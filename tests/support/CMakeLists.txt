# nb_test_support: helpers for tests that drive real processes (viewer, samples, clients).
add_library(nb_test_support STATIC child_process.cpp child_process.h scene_pixels.h)
nubuck_set_defaults(nb_test_support)
target_include_directories(nb_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

# nb_test_browser: a real headless Chromium driven over the DevTools protocol (Qt).
find_package(Qt6 REQUIRED COMPONENTS Core WebSockets)
add_library(nb_test_browser STATIC headless_browser.cpp headless_browser.h)
nubuck_set_defaults(nb_test_browser)
target_include_directories(nb_test_browser PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(nb_test_browser PUBLIC Qt6::Core PRIVATE Qt6::WebSockets)
