# nb_viewer_net: decoding and validation of client frames, encoding of the viewer's
# frames. The only viewer library that sees protobuf types (privately).
add_library(nb_viewer_net STATIC
  frame_decoder.cpp
  frame_encoder.cpp
  fuzz_entry.cpp
  lecture_codec.cpp lecture_codec.h
  lecture_json.cpp lecture_json.h
  recording_reader.cpp recording_reader.h
  wire_enums.h
  wire_world.h
  session_decoder.cpp)
nubuck_set_defaults(nb_viewer_net)
target_link_libraries(nb_viewer_net PUBLIC nb_viewer_world PRIVATE nb_proto)
