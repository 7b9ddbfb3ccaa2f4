#pragma once

#include "render/rgba_image.h"

#include <optional>
#include <string>

namespace nb::viewer::ui {

/// Pixel height at which labels are rasterized: the renderer scales the image to the
/// label's world height (with mipmaps for small labels), so this bounds the sharpness of
/// a label seen from close by.
inline constexpr int kLabelPixelHeight = 64;
/// The widest label image, and the most characters of a text that are drawn.
inline constexpr int kLabelMaxWidth = 4096;
inline constexpr int kLabelMaxCharacters = 512;

/// The image of the first line of a text (UTF-8) for a render::RenderLabel: white glyphs
/// with their coverage in alpha, kLabelPixelHeight rows, as wide as the text (at most
/// kLabelMaxWidth pixels and kLabelMaxCharacters characters; longer texts end in an
/// ellipsis). Uses the application's default sans-serif
/// font through Qt, which needs a QGuiApplication: without one, or for an empty text,
/// there is no image.
std::optional<render::RgbaImage> labelImage(const std::string& text);

}  // namespace nb::viewer::ui
