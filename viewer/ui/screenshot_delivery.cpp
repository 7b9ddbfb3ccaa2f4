#include "ui/screenshot_delivery.h"

namespace nb::viewer::ui {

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

}  // namespace nb::viewer::ui
