#pragma once

#include "viewer/render/rgba_image.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace nb::viewer::render::testing {

/// How two renders may differ and still count as equal: a pixel differs when any channel
/// differs by more than `channelTolerance`; at most `maxDifferingFraction` of the pixels
/// may differ. Mesa point releases move edges by a pixel, not colors by much.
/// A thin feature (a dashed line, a small disc) covers fewer pixels than that fraction, so
/// with `maxUnmatchedPixels` >= 0 a second count bounds what a one-pixel move cannot
/// explain: pixels with no pixel of the same colour (within `channelTolerance`) in the
/// other image's 3x3 neighbourhood, looked for both ways, so a feature that is lost and
/// one that appears both count.
struct ImageTolerance {
    int channelTolerance = 10;
    double maxDifferingFraction = 0.005;
    long long maxUnmatchedPixels = -1;  // negative: not checked
};

struct ImageComparison {
    bool sameSize = false;
    long long differingPixels = 0;
    double differingFraction = 1.0;
    int maxChannelDifference = 0;
    long long unmatchedPixels = 0;
    bool passes(const ImageTolerance& tolerance) const {
        return sameSize && differingFraction <= tolerance.maxDifferingFraction &&
               (tolerance.maxUnmatchedPixels < 0 ||
                unmatchedPixels <= tolerance.maxUnmatchedPixels);
    }
};

namespace detail {
inline int channelDistance(const RgbaImage& a, int ax, int ay, const RgbaImage& b, int bx, int by) {
    const std::uint8_t* p = a.pixel(ax, ay);
    const std::uint8_t* q = b.pixel(bx, by);
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
        worst = std::max(worst, std::abs(int(p[c]) - int(q[c])));
    }
    return worst;
}

// Whether the pixel (x, y) of `a` has a pixel within `tolerance` in the 3x3 neighbourhood
// of (x, y) in `b` (same size).
inline bool matchedNearby(const RgbaImage& a, const RgbaImage& b, int x, int y, int tolerance) {
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const int bx = x + dx, by = y + dy;
            if (bx >= 0 && by >= 0 && bx < b.width && by < b.height &&
                channelDistance(a, x, y, b, bx, by) <= tolerance) {
                return true;
            }
        }
    }
    return false;
}
}  // namespace detail

inline ImageComparison compareImages(const RgbaImage& actual, const RgbaImage& expected,
                                     const ImageTolerance& tolerance) {
    ImageComparison result;
    result.sameSize = actual.width == expected.width && actual.height == expected.height &&
                      actual.pixels.size() == expected.pixels.size();
    if (!result.sameSize || actual.pixels.empty()) {
        return result;
    }
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            const int worst = detail::channelDistance(actual, x, y, expected, x, y);
            result.maxChannelDifference = std::max(result.maxChannelDifference, worst);
            if (worst <= tolerance.channelTolerance) {
                continue;
            }
            ++result.differingPixels;
            if (tolerance.maxUnmatchedPixels >= 0 &&
                (!detail::matchedNearby(actual, expected, x, y, tolerance.channelTolerance) ||
                 !detail::matchedNearby(expected, actual, x, y, tolerance.channelTolerance))) {
                ++result.unmatchedPixels;
            }
        }
    }
    result.differingFraction = double(result.differingPixels) / double(actual.pixels.size() / 4);
    return result;
}

/// Where committed goldens live, and where tests write what they rendered (the input of
/// tests/render/accept_goldens.sh).
// The test environment names the folders; the build's own paths are the fallback when
// a test binary runs by hand.
inline std::filesystem::path goldenDir() {
    const char* source = std::getenv("NUBUCK_SOURCE_DIR");
    return std::filesystem::path(source ? source : NB_TEST_SOURCE_DIR) / "tests" / "render" /
           "golden";
}

inline std::filesystem::path renderOutputDir() {
    const char* binary = std::getenv("NUBUCK_BINARY_DIR");
    return std::filesystem::path(binary ? binary : NB_TEST_BINARY_DIR) / "render-output";
}

}  // namespace nb::viewer::render::testing
