#pragma once

#include "viewer/render/rgba_image.h"

#include <cstdlib>
#include <filesystem>
#include <string>

namespace nb::viewer::render::testing {

/// How two renders may differ and still count as equal: a pixel differs when any channel
/// differs by more than `channelTolerance`; at most `maxDifferingFraction` of the pixels
/// may differ. Mesa point releases move edges by a pixel, not colors by much.
struct ImageTolerance {
    int channelTolerance = 10;
    double maxDifferingFraction = 0.005;
};

struct ImageComparison {
    bool sameSize = false;
    long long differingPixels = 0;
    double differingFraction = 1.0;
    int maxChannelDifference = 0;
    bool passes(const ImageTolerance& tolerance) const {
        return sameSize && differingFraction <= tolerance.maxDifferingFraction;
    }
};

inline ImageComparison compareImages(const RgbaImage& actual, const RgbaImage& expected,
                                     const ImageTolerance& tolerance) {
    ImageComparison result;
    result.sameSize = actual.width == expected.width && actual.height == expected.height &&
                      actual.pixels.size() == expected.pixels.size();
    if (!result.sameSize || actual.pixels.empty()) {
        return result;
    }
    for (std::size_t i = 0; i < actual.pixels.size(); i += 4) {
        int worst = 0;
        for (std::size_t c = 0; c < 4; ++c) {
            worst =
                std::max(worst, std::abs(int(actual.pixels[i + c]) - int(expected.pixels[i + c])));
        }
        result.maxChannelDifference = std::max(result.maxChannelDifference, worst);
        if (worst > tolerance.channelTolerance) {
            ++result.differingPixels;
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
