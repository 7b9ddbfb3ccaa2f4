#include "viewer/video/video_options.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "viewer/video/video_encoder_names.h"

namespace nb::viewer::video {

namespace {

std::string lowerExtension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return extension;
}

// Whether `path` can be written, without leaving anything behind: an existing file is
// opened for writing (not truncated), a new one is created exclusively and removed again.
bool probeWritable(const std::string& path, std::string& error) {
    std::error_code ec;
    const std::filesystem::path file(path);
    const std::filesystem::path folder =
        file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
    if (!std::filesystem::is_directory(folder, ec)) {
        error = "the folder " + folder.string() + " of " + path + " does not exist";
        return false;
    }
    if (std::filesystem::is_directory(file, ec)) {
        error = path + " is a folder, not a video file";
        return false;
    }
    const bool exists = std::filesystem::exists(file, ec);
    const int fd = exists ? ::open(path.c_str(), O_WRONLY | O_CLOEXEC)
                          : ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    ::close(fd);
    if (!exists)
        ::unlink(path.c_str());
    return true;
}

}  // namespace

std::optional<VideoCodec> codecForPath(const std::string& path) {
    const std::string extension = lowerExtension(path);
    if (extension == ".mp4")
        return VideoCodec::H264;
    if (extension == ".webm")
        return VideoCodec::Vp9;
    return std::nullopt;
}

const char* codecName(VideoCodec codec) {
    return codec == VideoCodec::H264 ? "H.264" : "VP9";
}

bool VideoOptions::validate(std::string& error) const {
    const std::optional<VideoCodec> codec = codecForPath(path);
    if (path.empty()) {
        error = "no video file given";
        return false;
    }
    if (!codec) {
        error = "unknown video container '" + lowerExtension(path) + "' of " + path +
                ": use .mp4 (H.264) or .webm (VP9)";
        return false;
    }
    if (!av_guess_format(muxerName(*codec), nullptr, nullptr)) {
        error = std::string("this libavformat has no ") + muxerName(*codec) + " muxer";
        return false;
    }
    if (!avcodec_find_encoder_by_name(encoderName(*codec))) {
        error = std::string("this libavcodec has no ") + codecName(*codec) + " encoder (" +
                encoderName(*codec) + ")";
        return false;
    }
    if (widthPx <= 0 || heightPx <= 0 || widthPx > kMaxSidePx || heightPx > kMaxSidePx) {
        error = "the video size " + std::to_string(widthPx) + "x" + std::to_string(heightPx) +
                " is out of range: width and height must be 2.." + std::to_string(kMaxSidePx);
        return false;
    }
    if (widthPx % 2 != 0 || heightPx % 2 != 0) {
        error = "the video size " + std::to_string(widthPx) + "x" + std::to_string(heightPx) +
                " is odd: yuv420p video needs an even width and height";
        return false;
    }
    if (fps < kMinFps || fps > kMaxFps) {
        error = "the frame rate " + std::to_string(fps) +
                " is out of range: " + std::to_string(kMinFps) + ".." + std::to_string(kMaxFps) +
                " frames per second";
        return false;
    }
    return probeWritable(path, error);
}

}  // namespace nb::viewer::video
