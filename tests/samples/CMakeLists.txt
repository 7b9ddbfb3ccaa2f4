# The samples run against a real viewer (labels `integration` and `samples`).
find_package(Qt6 REQUIRED COMPONENTS Gui Svg)
find_package(glm REQUIRED)
nubuck_add_gtest(samples_test
  SOURCES samples_test.cpp
  LIBRARIES nb_test_support nbclient Qt6::Gui Qt6::Svg glm::glm
  LABELS integration samples
  TIMEOUT 300)
# scene_pixels.h reads the viewer's background colours (viewer/render/frame_look.h).
target_include_directories(samples_test PRIVATE "${PROJECT_SOURCE_DIR}")
add_dependencies(samples_test nubuck hello_mesh cgal_convex_hull vdh_demo delaunay3_demo
  preparata_hong lawson_flips)
# The inputs shipped with the samples (the wedge-and-box pair).
target_compile_definitions(samples_test PRIVATE NUBUCK_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
