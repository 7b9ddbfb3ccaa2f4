// nb::Color <-> 0xRRGGBBAA.
#include "nb/color.h"

#include <algorithm>
#include <cmath>

namespace nb {

namespace {

std::uint32_t to8(float c) {
    if (!(c >= 0.0f))
        return 0;  // NaN and negatives
    return static_cast<std::uint32_t>(std::lround(std::min(c, 1.0f) * 255.0f));
}

}  // namespace

Color Color::fromRgba8(std::uint32_t rgba) {
    return {static_cast<float>((rgba >> 24) & 0xff) / 255.0f,
            static_cast<float>((rgba >> 16) & 0xff) / 255.0f,
            static_cast<float>((rgba >> 8) & 0xff) / 255.0f,
            static_cast<float>(rgba & 0xff) / 255.0f};
}

std::uint32_t Color::toRgba8() const {
    return (to8(r) << 24) | (to8(g) << 16) | (to8(b) << 8) | to8(a);
}

}  // namespace nb
