#pragma once

#include "render/rgba_image.h"

#include "viewer/app/viewer_host.h"

namespace nb::viewer::ui {

/// Turns a rendered screenshot into the reply a ScreenshotRequest asks for: writes the
/// PNG to `request.path` when one is given and encodes it into the result when
/// `request.returnPng` is set. Shared by every host that renders screenshots (the main
/// window and the headless host), so they answer the protocol the same way.
ScreenshotResult deliverScreenshot(const render::RgbaImage& image,
                                   const ScreenshotRequest& request);

}  // namespace nb::viewer::ui
