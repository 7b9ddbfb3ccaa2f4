# Lectures between real viewer processes over real CURVE sockets: a presenter
# (`nubuck --lecture`), students (`nubuck --join`), relays (`nubuck-relay`).
find_package(cppzmq REQUIRED)

nubuck_add_gtest(nb_classroom_lecture_test LABELS classroom
  SOURCES lecture_test.cpp lecture_hostile_test.cpp
  LIBRARIES nb_test_support nbclient cppzmq
  TIMEOUT 240)
target_include_directories(nb_classroom_lecture_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/integration")
add_dependencies(nb_classroom_lecture_test nubuck nubuck-relay)

# Browser students: the presenter's and the relay's --web, real headless Chromium.
find_package(Qt6 REQUIRED COMPONENTS Gui Network WebSockets)
find_package(glm REQUIRED)
nubuck_add_gtest(nb_classroom_web_lecture_test LABELS classroom
  SOURCES web_lecture_test.cpp
  LIBRARIES nb_test_support nb_test_browser nbclient cppzmq Qt6::Gui Qt6::Network Qt6::WebSockets
  TIMEOUT 300)
target_include_directories(nb_classroom_web_lecture_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/integration" "${PROJECT_SOURCE_DIR}")
target_link_libraries(nb_classroom_web_lecture_test PRIVATE glm::glm)
add_dependencies(nb_classroom_web_lecture_test nubuck nubuck-relay)
