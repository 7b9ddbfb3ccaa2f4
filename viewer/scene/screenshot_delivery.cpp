#include "viewer/scene/screenshot_delivery.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace nb::viewer::scene {

ScreenshotResult deliverScreenshot(const render::RgbaImage& image,
                                   const ScreenshotRequest& request) {
    ScreenshotResult result;
    result.width = std::uint32_t(image.width);
    result.height = std::uint32_t(image.height);
    if (!request.path.empty()) {
        if (!render::writePng(image, request.path, result.error))
            return result;
        result.path = request.path;
    }
    if (request.returnPng)
        result.png = render::encodePng(image);
    return result;
}

ScreenshotResult deliverSvg(const World& world, const SvgView& view,
                            const ScreenshotRequest& request) {
    ScreenshotResult result;
    std::string svg = exportSvg(world, view, result.error);
    if (!result.error.empty()) {
        return result;
    }
    result.width = std::uint32_t(view.sizePx.x);
    result.height = std::uint32_t(view.sizePx.y);
    if (!request.path.empty()) {
        std::ofstream file(request.path, std::ios::binary | std::ios::trunc);
        if (!file || !file.write(svg.data(), std::streamsize(svg.size())) || !file.flush()) {
            result.error = "cannot write " + request.path + ": " + std::strerror(errno);
            return result;
        }
        result.path = request.path;
    }
    if (request.returnPng) {
        result.svg = std::move(svg);
    }
    return result;
}

}  // namespace nb::viewer::scene
