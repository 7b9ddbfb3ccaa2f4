#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "viewer/render/rgba_image.h"
#include "viewer/video/video_options.h"

namespace nb::viewer::video {

/// Encodes RGBA frames into a video file through FFmpeg: RGBA to yuv420p (libswscale),
/// H.264 or VP9 (libavcodec), MP4 or WebM (libavformat). Frame i is shown at i / fps.
/// The file is complete only after finish(); a writer destroyed before that leaves a
/// file that may not play. FFmpeg's types stay behind the pointer to its implementation.
///
/// Not thread-safe; one writer per file.
class VideoWriter {
public:
    /// Opens the encoder and the file. Expects options that validate(); nullptr with the
    /// reason in `error` otherwise or when FFmpeg refuses.
    static std::unique_ptr<VideoWriter> create(const VideoOptions& options, std::string& error);
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    /// Encodes the next frame. Expects an image of the options' size; false with the
    /// reason otherwise or when encoding or writing fails.
    bool write(const render::RgbaImage& frame, std::string& error);
    /// Flushes the encoder and writes the file's trailer. False with the reason on failure.
    /// Idempotent.
    bool finish(std::string& error);

    std::int64_t framesWritten() const;
    const VideoOptions& options() const;

private:
    struct Ffmpeg;
    explicit VideoWriter(const VideoOptions& options);

    std::unique_ptr<Ffmpeg> _ffmpeg;
};

}  // namespace nb::viewer::video
