/// \file
/// nb::VideoRequest: a video of the viewer's timeline, rendered by the viewer.
/// \ingroup queries
#pragma once

#include <cstdint>
#include <string>

namespace nb {

/// \addtogroup queries
/// @{

/// What Session::trySaveVideo asks the viewer to render: steps `fromStep`..`toStep` of its
/// timeline (step k is the world after the k-th step of the history: a step checkpoint,
/// or 100 ms of changes of a client that never steps), each shown for `stepSecs`, offline
/// and deterministically, into a file the viewer writes. Zeros take the defaults.
struct VideoRequest {
    /// Where the viewer writes the video: `.mp4` (H.264) or `.webm` (VP9). Required.
    std::string path{};
    /// Width in pixels, even (0: 1280).
    std::uint32_t width = 0;
    /// Height in pixels, even (0: 960).
    std::uint32_t height = 0;
    /// Frames per second, 1 to 240 (0: 30).
    std::uint32_t fps = 0;
    /// The first step shown (0: the oldest step the viewer keeps).
    std::uint32_t fromStep = 0;
    /// The last step shown (0: the newest).
    std::uint32_t toStep = 0;
    /// How long each step is shown, in seconds (0: 1 s).
    double stepSecs = 0.0;
};

/// What Session::trySaveVideo returns: the video the viewer wrote.
struct Video {
    /// Where the viewer wrote it.
    std::string path{};
    /// Width in pixels.
    std::uint32_t width = 0;
    /// Height in pixels.
    std::uint32_t height = 0;
    /// Frames per second.
    std::uint32_t fps = 0;
    /// Frames written: round(stepSecs * fps) per step, more for a step whose animations
    /// ran longer (the video plays them at their times).
    std::uint64_t frames = 0;
    /// The first step rendered.
    std::uint32_t fromStep = 0;
    /// The last step rendered.
    std::uint32_t toStep = 0;
};

/// @}

}  // namespace nb
