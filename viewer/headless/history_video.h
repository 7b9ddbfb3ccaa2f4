#pragma once
// Steps of the timeline (core/history.h) rendered offline into a video file: each
// position of a range is shown in turn in the history's past world and rendered headless,
// for a fixed number of frames, so the video shows the algorithm step by step. Nothing
// waits for wall time or reads the screen; the same range gives the same frames.
//
// Frames: framesPerStep = round(stepSecs * fps), at least 1, per position of the range, or
// more for a step whose animations ran longer (History::stepDuration): ceil(duration * fps)
// + 1. Frame k of a step shows it k / fps into its play (History::showPlaying: its
// animations at their times), then its end.
//
// Used by the window (File > Export Video...) and by both hosts' answer to a client's
// VideoQuery.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "viewer/video/video_options.h"
#include "viewer/world/host_requests.h"

namespace nb::viewer {
class History;
}

namespace nb::viewer::headless {

struct HistoryVideoOptions {
    static constexpr double kMaxStepSecs = 3600.0;

    video::VideoOptions video;
    std::size_t fromPosition = 0;
    std::size_t toPosition = 0;
    double stepSecs = 1.0;
    /// Multisampling of the frames (samples per pixel, 0 = none).
    int samples = 4;
    /// The camera of every frame; without one the first frame with content is framed and
    /// the camera stays.
    std::optional<CameraState> camera;
    /// Called after each frame with the frames done and the total; returning false cancels
    /// the export (an error, and the partial file is removed).
    std::function<bool(std::int64_t done, std::int64_t total)> progress;

    /// round(stepSecs * fps), at least 1.
    std::int64_t framesPerStep() const;
    /// The frames of the step at `position`: framesPerStep(), or more while it played.
    std::int64_t framesOfStep(const History& history, std::size_t position) const;
    /// Of the whole range.
    std::int64_t frameCount(const History& history) const;
};

/// Fills `options` from a client's request (zeros take their defaults: 1280 x 960, 30 fps,
/// the whole history, 1 s per step) and checks everything: the video options
/// (VideoOptions::validate), a range inside the positions `history` keeps, from <= to, and
/// a history that holds at least one step. False with a message that names the argument.
bool historyVideoOptions(const VideoRequest& request, const History& history,
                         HistoryVideoOptions& options, std::string& error);

/// Checks `options` against `history` as historyVideoOptions does.
bool checkHistoryVideo(const HistoryVideoOptions& options, const History& history,
                       std::string& error);

/// Renders the range into `options.video`, then shows again what the history showed before
/// (a past position, or the live world). Checks everything before any work; a failure or
/// a cancel later leaves no file behind. Expects a QGuiApplication (text labels use Qt's
/// fonts) and no other GL context current on this thread (EGL refuses then). Returns the
/// frames written, nothing with a message on any error.
std::optional<std::int64_t> renderHistoryVideo(History& history, const HistoryVideoOptions& options,
                                               std::string& error);

/// renderHistoryVideo for a client's request, as the hosts answer a VideoQuery.
VideoResult saveHistoryVideo(const VideoRequest& request, History& history,
                             std::optional<CameraState> camera,
                             std::function<bool(std::int64_t, std::int64_t)> progress = {});

}  // namespace nb::viewer::headless
