/// \file
/// nb::Color: an RGBA colour with components in [0, 1].
/// \ingroup graph
#pragma once

#include <cstdint>

namespace nb {

/// \addtogroup graph
/// @{

/// An RGBA colour with components in [0, 1] (alpha 1 is opaque). A plain value.
struct Color {
    /// Red.
    float r = 1.0f;
    /// Green.
    float g = 1.0f;
    /// Blue.
    float b = 1.0f;
    /// Alpha (opacity).
    float a = 1.0f;

    /// From 0xRRGGBBAA.
    static Color fromRgba8(std::uint32_t rgba);
    /// To 0xRRGGBBAA, each component clamped to [0, 1] and rounded to 8 bits. This is
    /// the precision of per-element colours on the wire.
    std::uint32_t toRgba8() const;

    friend bool operator==(const Color&, const Color&) = default;
};

/// @}

}  // namespace nb
