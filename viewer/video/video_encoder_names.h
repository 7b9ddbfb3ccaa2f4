#pragma once
// The FFmpeg names behind each VideoCodec (private to this folder's .cpp files).

#include "viewer/video/video_options.h"

namespace nb::viewer::video {

inline const char* encoderName(VideoCodec codec) {
    return codec == VideoCodec::H264 ? "libx264" : "libvpx-vp9";
}

inline const char* muxerName(VideoCodec codec) {
    return codec == VideoCodec::H264 ? "mp4" : "webm";
}

}  // namespace nb::viewer::video
