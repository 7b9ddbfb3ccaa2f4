#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace nb::viewer::video {

/// The video codecs a VideoWriter encodes, each in the container its file name ends with.
enum class VideoCodec : std::uint8_t {
    H264,  ///< `.mp4`: H.264 (libx264), yuv420p
    Vp9,   ///< `.webm`: VP9 (libvpx-vp9), yuv420p
};

/// The codec a file name asks for by its extension (case-insensitive), or nullopt.
std::optional<VideoCodec> codecForPath(const std::string& path);
/// "H.264" or "VP9", for messages.
const char* codecName(VideoCodec codec);

/// What video file to make: where, how large and how fast. The codec follows from the
/// file's extension (codecForPath).
struct VideoOptions {
    static constexpr int kMinFps = 1;
    static constexpr int kMaxFps = 240;
    static constexpr int kMaxSidePx = 8192;

    std::string path;
    int widthPx = 1280;
    int heightPx = 960;
    int fps = 30;

    /// Checks everything a VideoWriter needs before any work is done: a known extension
    /// (.mp4, .webm) whose encoder this libavcodec has, a positive, even size up to
    /// kMaxSidePx (yuv420p halves both), fps in kMinFps..kMaxFps, and an output folder
    /// that exists and where the file can be written (probed by creating and removing it
    /// when it does not exist yet; an existing file is left as it is). False with a message
    /// that names the argument otherwise.
    bool validate(std::string& error) const;
};

}  // namespace nb::viewer::video
