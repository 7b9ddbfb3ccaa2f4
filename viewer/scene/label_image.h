#pragma once

#include "viewer/render/rgba_image.h"

#include <optional>
#include <string>

namespace nb::viewer::scene {

/// Pixel height at which labels are rasterized: the renderer scales the image to the
/// label's world height (with mipmaps for small labels), so this bounds the sharpness of
/// a label seen from close by.
inline constexpr int kLabelPixelHeight = 64;
/// The widest label image, and the most characters of a text that are drawn.
inline constexpr int kLabelMaxWidth = 4096;
inline constexpr int kLabelMaxCharacters = 512;

/// Pixel height at which labels of vertices, edges and faces are rasterized (they are
/// drawn at a fixed pixel height, kElementLabelDrawnHeight, twice that in a 2x screenshot).
inline constexpr int kElementLabelPixelHeight = 32;
inline constexpr float kElementLabelDrawnHeight = 16.0f;
/// The outline around haloed glyphs, in image pixels.
inline constexpr double kHaloPx = 2.5;

/// The image of the first line of a text (UTF-8) for a render::RenderLabel: white glyphs
/// with their coverage in alpha, `pixelHeight` rows, as wide as the text (at most
/// kLabelMaxWidth pixels and kLabelMaxCharacters characters; longer texts end in an
/// ellipsis). Uses the application's default sans-serif
/// font through Qt, which needs a QGuiApplication: without one, or for an empty text,
/// there is no image.
///
/// With `halo`, the glyphs get a kHaloPx wide outline: the image's rgb is then 1 on the
/// glyphs and 0 on the outline (alpha covers both), which the renderer draws in the
/// label's color and its halo color, so the text reads on dark and light surfaces alike.
std::optional<render::RgbaImage> labelImage(const std::string& text,
                                            int pixelHeight = kLabelPixelHeight, bool halo = false);

}  // namespace nb::viewer::scene
