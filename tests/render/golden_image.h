// Golden images: a render compared with the committed picture of the same name. New or
// changed images: review build/<preset>/render-output/*.png, then run
// tests/render/accept_goldens.sh.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "image_compare.h"
#include "viewer/render/offscreen_renderer.h"

namespace nb::viewer::render::testing {

// Edges that move by a pixel may change up to 0.5 % of the pixels, and thin features are
// smaller than that: the dashed hidden lines of element_styles_hidden_lines are 181 pixels
// (0.31 %), one vertex disc of cube_perspective about 60. Lost, each leaves that many
// pixels with no pixel of their colour nearby (measured: 203 and 160 for the hidden lines
// and the square vertices of element_styles_hidden_lines). A one-pixel move of the whole
// view leaves 0 to 4 such pixels, a sub-pixel move up to 77 while over 1.4 % differ.
inline constexpr ImageTolerance kGoldenTolerance{10, 0.005, 24};

/// Writes `image` to render-output/<name>.png and expects it to match golden/<name>.png.
inline void expectMatchesGolden(const RgbaImage& image, const std::string& name) {
    std::filesystem::create_directories(renderOutputDir());
    const auto written = renderOutputDir() / (name + ".png");
    std::string error;
    ASSERT_TRUE(writePng(image, written.string(), error)) << error;
    const auto goldenPath = goldenDir() / (name + ".png");
    ASSERT_TRUE(std::filesystem::exists(goldenPath))
        << "no golden " << goldenPath << "; review " << written
        << " and accept it with tests/render/accept_goldens.sh";
    const auto golden = readPng(goldenPath.string(), error);
    ASSERT_TRUE(golden.has_value()) << error;
    const auto comparison = compareImages(image, *golden, kGoldenTolerance);
    EXPECT_TRUE(comparison.passes(kGoldenTolerance))
        << name << ": " << comparison.differingPixels << " pixels ("
        << comparison.differingFraction * 100.0 << " %) differ, " << comparison.unmatchedPixels
        << " of them not within a pixel of their colour, "
        << "max channel difference " << comparison.maxChannelDifference << "; actual image in "
        << written;
}

}  // namespace nb::viewer::render::testing
