#pragma once
// A recording (`NUBUCK_RECORD`) rendered offline into a video file: the recording is played
// into a viewer core of its own by the video's frame clock (core/recording_player.h), and
// frame i is rendered headless at exactly t = i / fps after the first message, with the
// animations at that time; nothing waits for wall time or for the screen.
//
// Frames: N = ceil(duration * fps) + 1, where duration runs from the first recorded message
// to the last, so the first frame shows the world after the first message and the last
// one the world after every message. While an animation that ends by itself (not one that
// runs until it is stopped) still runs after the last message, frames go on until it
// ends, at most kMaxTailSecs more.
//
// The camera is the recording's (SetCamera) or frames the first frame with content and
// stays (HeadlessHostOptions::frameOnce), so the view does not follow moving content.

#include <cstdint>
#include <functional>
#include <string>

#include "viewer/video/video_options.h"

namespace nb::viewer::headless {

struct RecordingVideoOptions {
    static constexpr int kMaxTailSecs = 60;
    /// Longer recordings are refused (a corrupt time could ask for centuries of video).
    static constexpr int kMaxHours = 24;

    std::string recordingPath;
    video::VideoOptions video;
    /// Multisampling of the frames (samples per pixel, 0 = none).
    int samples = 4;
    /// Called after each frame with the frames done and the frames known so far (the
    /// total grows only while an animation outlasts the recording); returning false
    /// cancels the export (an error, and the partial file is removed).
    std::function<bool(std::int64_t done, std::int64_t total)> progress;
};

struct RecordingVideoStats {
    std::int64_t frames = 0;
    double durationSecs = 0.0;  ///< of the recording, first message to last
    std::size_t messages = 0;   ///< played (queries left out)
    std::string clientName;
};

/// Renders `options.recordingPath` into `options.video`. Checks the video options and reads
/// the whole recording's framing before anything is created or rendered; a recording or
/// GL failure found later leaves no file behind. Expects a QGuiApplication (text labels are
/// drawn with Qt's fonts). False with a message on any error.
bool renderRecordingVideo(const RecordingVideoOptions& options, RecordingVideoStats& stats,
                          std::string& error);

}  // namespace nb::viewer::headless
