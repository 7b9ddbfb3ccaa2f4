#pragma once

#include "viewer/render/rgba_image.h"
#include "viewer/scene/svg_export.h"

#include "viewer/core/viewer_host.h"

namespace nb::viewer::scene {

/// Turns a rendered screenshot into the reply a ScreenshotRequest asks for: writes the
/// PNG to `request.path` when one is given and encodes it into the result when
/// `request.returnPng` is set. Shared by every host that renders screenshots (the main
/// window and the headless host), so they answer the protocol the same way.
ScreenshotResult deliverScreenshot(const render::RgbaImage& image,
                                   const ScreenshotRequest& request);

/// The same for an SVG export of `view` (ImageFormat::Svg): draws it, writes it to
/// `request.path` and returns it when asked.
ScreenshotResult deliverSvg(const World& world, const SvgView& view,
                            const ScreenshotRequest& request);

}  // namespace nb::viewer::scene
