# nb_proto: the generated protocol v1 code. Private to libnbclient's and the viewer's
# encoders/decoders; never exposed through a public header.
find_package(Protobuf REQUIRED)

set(NUBUCK_PROTO_FILES
  nubuck/v1/common.proto
  nubuck/v1/entity.proto
  nubuck/v1/graph.proto
  nubuck/v1/ui.proto
  nubuck/v1/animation.proto
  nubuck/v1/query.proto
  nubuck/v1/event.proto
  nubuck/v1/envelope.proto
  nubuck/v1/lecture.proto)

add_library(nb_proto STATIC ${NUBUCK_PROTO_FILES})
add_library(nubuck::proto ALIAS nb_proto)
set_target_properties(nb_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(nb_proto PUBLIC cxx_std_20)
target_link_libraries(nb_proto PUBLIC protobuf::libprotobuf)
target_include_directories(nb_proto PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>")
protobuf_generate(TARGET nb_proto LANGUAGE cpp
  IMPORT_DIRS "${CMAKE_CURRENT_SOURCE_DIR}"
  PROTOC_OUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
