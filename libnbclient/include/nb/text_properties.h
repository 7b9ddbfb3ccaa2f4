/// \file
/// Properties of a text label entity.
/// \ingroup entities
#pragma once

#include <optional>
#include <string>

#include "nb/color.h"
#include "nb/vec3.h"

namespace nb {

/// \addtogroup entities
/// @{

/// Properties of a text label. Only the fields that are set change.
struct TextProperties {
    /// The text shown (UTF-8).
    std::optional<std::string> text{};
    /// Where its anchor is, in world space.
    std::optional<Vec3> worldPosition{};
    /// Its colour.
    std::optional<Color> color{};
    std::optional<float> size{};  ///< height in world units, > 0
    /// Hidden texts are not drawn.
    std::optional<bool> visible{};

    /// Sets every field that `other` sets.
    void merge(const TextProperties& other);
    friend bool operator==(const TextProperties&, const TextProperties&) = default;
};

/// @}

}  // namespace nb
