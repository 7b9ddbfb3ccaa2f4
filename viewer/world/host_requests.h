#pragma once
// Requests the core forwards to its host (camera, screenshots, videos), as plain values.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace nb::viewer {

struct CameraState {
    glm::dvec3 eye{0.0, 0.0, 5.0};
    glm::dvec3 target{0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fovYDegrees = 45.0;
    bool orthographic = false;
};

// Where the presenter's cursor is over its render view, in [0, 1] from the top left.
struct PointerState {
    bool inside = false;
    double x = 0.0;
    double y = 0.0;
    bool operator==(const PointerState&) const = default;
};

enum class ImageFormat : std::uint8_t { Png = 0, Svg = 1 };

struct ScreenshotRequest {
    std::uint32_t width = 0;  // 0 = the render view's size
    std::uint32_t height = 0;
    std::string path;        // non-empty: write the image there
    bool returnPng = false;  // the reply carries the image (png, or svg for ImageFormat::Svg)
    ImageFormat format = ImageFormat::Png;
};

struct ScreenshotResult {
    std::string error;  // non-empty: failed
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::string path;
    std::vector<std::uint8_t> png;  // filled when requested
    std::string svg;                // ImageFormat::Svg, filled when requested
};

// A video of steps of the timeline (the history): positions fromStep..toStep, each shown
// for stepSecs. Zeros take the defaults.
struct VideoRequest {
    std::string path;            // .mp4 (H.264) or .webm (VP9)
    std::uint32_t width = 0;     // 0 = 1280
    std::uint32_t height = 0;    // 0 = 960
    std::uint32_t fps = 0;       // 0 = 30
    std::uint32_t fromStep = 0;  // 0 = the oldest step kept
    std::uint32_t toStep = 0;    // 0 = the newest step
    double stepSecs = 0.0;       // 0 = 1 s
};

struct VideoResult {
    std::string error;  // non-empty: failed, and no file was left behind
    std::string path;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint32_t fps = 0;
    std::uint64_t frames = 0;
    std::uint32_t fromStep = 0;  // the range rendered
    std::uint32_t toStep = 0;
};

}  // namespace nb::viewer
