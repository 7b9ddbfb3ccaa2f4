#include "viewer/headless/headless_host.h"

#include "viewer/headless/history_video.h"

#include "viewer/render/egl_headless_context.h"
#include "viewer/render/offscreen_renderer.h"
#include "viewer/render/renderer.h"
#include "viewer/scene/camera_state.h"
#include "viewer/scene/scene_grid.h"
#include "viewer/scene/scene_sync.h"
#include "viewer/scene/screenshot_delivery.h"

#include "viewer/world/world.h"

namespace nb::viewer::headless {

struct HeadlessHost::Gl {
    std::unique_ptr<render::EglHeadlessContext> context;
    render::Renderer renderer;
    render::RenderScene scene;
    scene::SceneSync sync{scene};
};

HeadlessHost::HeadlessHost(const World& world, HeadlessHostOptions options)
    : _world(world), _options(options), _gl(std::make_unique<Gl>()) {}

std::unique_ptr<HeadlessHost> HeadlessHost::create(const World& world, HeadlessHostOptions options,
                                                   std::string& error) {
    std::unique_ptr<HeadlessHost> host(new HeadlessHost(world, options));
    host->_gl->context = render::EglHeadlessContext::create(error);
    if (!host->_gl->context) {
        return nullptr;
    }
    if (!host->_gl->renderer.initialize(error)) {
        return nullptr;
    }
    host->_gl->context->doneCurrent();
    return host;
}

HeadlessHost::~HeadlessHost() {
    if (_gl && _gl->context && _gl->context->makeCurrent()) {
        _gl->scene.releaseGl();
        _gl->renderer.releaseGl();
        _gl->context->doneCurrent();
    }
}

ScreenshotResult HeadlessHost::takeScreenshot(const ScreenshotRequest& request) {
    ScreenshotResult result;
    glm::ivec2 size(int(std::min<std::uint32_t>(request.width, 1u << 16)),
                    int(std::min<std::uint32_t>(request.height, 1u << 16)));
    if (size.x == 0 && size.y == 0) {
        size = _options.defaultSizePx;
    } else if (size.x == 0 || size.y == 0) {
        result.error = "screenshot width and height must both be 0 or both positive";
        return result;
    }
    if (request.format == ImageFormat::Svg) {
        if (!_cameraSet) {
            _camera.frameContent(scene::SceneSync::worldBounds(_world),
                                 float(size.x) / float(size.y));
        }
        scene::SvgView view;
        view.viewFromWorld = _camera.viewFromWorld();
        view.clipFromView = _camera.clipFromView(float(size.x) / float(size.y));
        view.sizePx = size;
        view.pixelScale = std::max(1.0f, float(size.y) / float(_options.defaultSizePx.y));
        return scene::deliverSvg(_world, view, request);
    }
    std::string error;
    const auto image = renderImage(size, error);
    if (!image) {
        result.error = error;
        return result;
    }
    return scene::deliverScreenshot(*image, request);
}

std::optional<render::RgbaImage> HeadlessHost::renderImage(glm::ivec2 size, std::string& error) {
    if (size.x <= 0 || size.y <= 0) {
        error = "an image needs a positive width and height";
        return std::nullopt;
    }
    if (!_gl->context->makeCurrent()) {
        error = "cannot make the headless GL context current";
        return std::nullopt;
    }
    _gl->sync.update(_world);
    if (!_cameraSet && !(_options.frameOnce && _framed)) {
        const input::Bounds bounds = scene::SceneSync::worldBounds(_world);
        _camera.frameContent(bounds, float(size.x) / float(size.y));
        _framed = !bounds.isEmpty();
    }
    render::FrameParams params;
    params.viewFromWorld = _camera.viewFromWorld();
    params.clipFromView = _camera.clipFromView(float(size.x) / float(size.y));
    if (_options.grid) {
        params.grid = scene::sceneGrid(_world, _camera.upAxis());
    }
    // Keep lines and points as thick, relative to the image, as in a 960 px tall view.
    params.pixelScale = std::max(1.0f, float(size.y) / float(_options.defaultSizePx.y));
    render::OffscreenOptions options;
    options.samples = _options.samples;
    auto image = render::renderImage(_gl->renderer, _gl->scene, params, size, options, error);
    _gl->context->doneCurrent();
    return image;
}

VideoResult HeadlessHost::saveVideo(const VideoRequest& request, History& history) {
    return saveHistoryVideo(
        request, history, _cameraSet ? std::optional(scene::cameraStateOf(_camera)) : std::nullopt);
}

std::optional<CameraState> HeadlessHost::camera() const {
    return scene::cameraStateOf(_camera);
}

std::string HeadlessHost::setCamera(const CameraState& camera, bool frameScene) {
    if (frameScene) {
        _camera.frame(scene::SceneSync::worldBounds(_world),
                      float(_options.defaultSizePx.x) / float(_options.defaultSizePx.y));
        _cameraSet = true;
        return {};
    }
    std::string error = scene::applyCameraState(camera, _camera);
    if (error.empty()) {
        _cameraSet = true;
    }
    return error;
}

}  // namespace nb::viewer::headless
