#pragma once

#include "viewer/input/camera.h"
#include "viewer/render/rgba_image.h"

#include "viewer/core/viewer_host.h"

#include <glm/vec2.hpp>

#include <memory>
#include <string>

namespace nb::viewer {
class History;
class World;
}  // namespace nb::viewer

namespace nb::viewer::headless {

struct HeadlessHostOptions {
    /// Size of screenshots that ask for 0 x 0 (there is no window to take it from).
    glm::ivec2 defaultSizePx{1280, 960};
    /// Multisampling of screenshots.
    int samples = 4;
    /// False: every image frames the world's content anew (screenshots) unless the camera
    /// was set. True: the first image of a non-empty world frames it, and later images keep
    /// that camera (a video's view does not follow its moving content).
    bool frameOnce = false;
    /// Draws the ground grid and the axes in every image (`nubuck --headless --grid`).
    bool grid = false;
};

/// The ViewerHost of `nubuck --headless`: no display at all. It renders the world with an
/// EGL surfaceless context into offscreen framebuffers when a screenshot is asked for
/// (over the protocol or from the command line), and keeps a camera that SetCamera and
/// CameraQuery use. The first screenshot frames the scene unless the camera was set.
///
/// Expects to be used on the thread that owns the world; the GL context is current on
/// that thread only while a screenshot renders.
class HeadlessHost : public ViewerHost {
public:
    /// Creates the EGL context and the renderer. Nullptr with the reason in `error` when
    /// headless GL is unavailable. `world` must outlive the host.
    static std::unique_ptr<HeadlessHost> create(const World& world, HeadlessHostOptions options,
                                                std::string& error);
    ~HeadlessHost() override;

    ScreenshotResult takeScreenshot(const ScreenshotRequest& request) override;
    /// Renders the steps asked for (history_video.h), with the camera that was set, if any.
    VideoResult saveVideo(const VideoRequest& request, History& history) override;
    /// Renders the world as it is now, `sizePx` large (both positive), as a screenshot
    /// would. Nullopt with the reason on failure.
    std::optional<render::RgbaImage> renderImage(glm::ivec2 sizePx, std::string& error);
    std::optional<CameraState> camera() const override;
    std::string setCamera(const CameraState& camera, bool frameScene) override;

    input::Camera& cameraModel() { return _camera; }

private:
    struct Gl;
    HeadlessHost(const World& world, HeadlessHostOptions options);

    const World& _world;
    HeadlessHostOptions _options;
    input::Camera _camera;
    bool _cameraSet = false;
    bool _framed = false;  // frameOnce: the camera framed the content once
    std::unique_ptr<Gl> _gl;
};

}  // namespace nb::viewer::headless
