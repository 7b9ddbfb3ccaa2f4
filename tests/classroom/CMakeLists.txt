# Lectures between real viewer processes over real CURVE sockets: a presenter
# (`nubuck --lecture`), students (`nubuck --join`), relays (`nubuck-relay`).
find_package(cppzmq REQUIRED)

nubuck_add_gtest(nb_classroom_lecture_test LABELS classroom
  SOURCES lecture_test.cpp lecture_hostile_test.cpp
  LIBRARIES nb_test_support nbclient cppzmq
  TIMEOUT 240)
target_include_directories(nb_classroom_lecture_test PRIVATE "${PROJECT_SOURCE_DIR}/tests/integration")
add_dependencies(nb_classroom_lecture_test nubuck nubuck-relay)
