# nb_test_support: helpers for tests that drive real processes (viewer, samples, clients).
add_library(nb_test_support STATIC child_process.cpp child_process.h scene_pixels.h)
nubuck_set_defaults(nb_test_support)
target_include_directories(nb_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
