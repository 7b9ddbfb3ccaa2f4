// A video file decoded with FFmpeg's libavformat and libavcodec, as a player would: the
// stream's size, frame rate and codec, the number of frames decoded, and the first and the
// last frame as RGBA (converted back with libswscale's default BT.601 limited range).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "viewer/render/rgba_image.h"

namespace nb::testsupport {

struct DecodedVideo {
    std::string codec;      // libavcodec's name of the stream's codec ("h264", "vp9")
    std::string container;  // the demuxer's name ("mov,mp4,m4a,3gp,3g2,mj2", "matroska,webm")
    int width = 0;
    int height = 0;
    int frameRateNum = 0;  // the stream's average frame rate
    int frameRateDen = 1;
    std::int64_t frames = 0;  // decoded, not as the header claims
    viewer::render::RgbaImage first;
    viewer::render::RgbaImage last;
    std::map<std::int64_t, viewer::render::RgbaImage> picked;  // by frame number, from 0
};

/// Decodes every frame of `path`, keeping the first, the last and those numbered in `pick`.
/// False with the reason when the file is no video FFmpeg can read.
bool decodeVideo(const std::string& path, const std::vector<std::int64_t>& pick,
                 DecodedVideo& video, std::string& error);

}  // namespace nb::testsupport
