# nb_viewer_video: video files of rendered frames (FFmpeg's libavcodec, libavformat and
# libswscale, Debian's): the options and their checks, and the encoder. Knows no world and
# no GL; FFmpeg's headers stay in its .cpp files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

add_library(nb_viewer_video STATIC
  video_encoder_names.h
  video_options.cpp video_options.h
  video_writer.cpp video_writer.h)
nubuck_set_defaults(nb_viewer_video)
target_link_libraries(nb_viewer_video PUBLIC nb_viewer_render PRIVATE PkgConfig::FFMPEG)
