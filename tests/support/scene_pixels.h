// sceneFraction: how much of a rendered view shows the scene rather than the viewer's
// background. A screenshot test that only counts colours or checks the size passes on an
// empty picture: the background gradient alone has over a hundred colours.
// Header-only; the test that includes it needs the viewer's include root and GLM.
#pragma once

#include <array>
#include <cstdlib>

#include <glm/common.hpp>

#include "viewer/render/frame_look.h"

namespace nb::testsupport {

/// A part of an image in fractions of its size: [left, right) x [top, bottom), 0 at the
/// top left, 1 at the bottom right.
struct ViewRegion {
    float left = 0.0f;
    float top = 0.0f;
    float right = 1.0f;
    float bottom = 1.0f;
};

/// Whether `pixel` (three 0-255 values) at row `y` of an image `height` rows high is off
/// the viewer's default background (render::Background: a vertical gradient, top colour at
/// the top row) by more than `tolerance` in some channel.
inline bool offBackground(const std::array<int, 3>& pixel, int y, int height, int tolerance = 12) {
    const viewer::render::Background background;
    const float towardsTop = 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
    const glm::vec3 expected = 255.0f * glm::mix(background.bottom, background.top, towardsTop);
    for (int c = 0; c < 3; ++c) {
        if (std::abs(pixel[c] - static_cast<int>(expected[c] + 0.5f)) > tolerance)
            return true;
    }
    return false;
}

/// The share of the pixels in `region` that are offBackground(). `rgbAt(x, y)` returns the
/// pixel as three 0-255 values, rows counted from the top. Expects width, height > 0.
template <class RgbAt>
double sceneFraction(int width, int height, ViewRegion region, RgbAt rgbAt, int tolerance = 12) {
    const int x0 = static_cast<int>(region.left * width);
    const int x1 = static_cast<int>(region.right * width);
    const int y0 = static_cast<int>(region.top * height);
    const int y1 = static_cast<int>(region.bottom * height);
    long long scene = 0;
    long long all = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            scene += offBackground(rgbAt(x, y), y, height, tolerance);
            ++all;
        }
    }
    return all > 0 ? static_cast<double>(scene) / static_cast<double>(all) : 0.0;
}

}  // namespace nb::testsupport
