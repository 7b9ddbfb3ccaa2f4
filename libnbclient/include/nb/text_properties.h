// Properties of a text label entity.
#pragma once

#include <optional>
#include <string>

#include "nb/color.h"
#include "nb/vec3.h"

namespace nb {

/// Properties of a text label. Only the fields that are set change.
struct TextProperties {
    std::optional<std::string> text;
    std::optional<Vec3> worldPosition;
    std::optional<Color> color;
    std::optional<float> size;  ///< height in world units, > 0
    std::optional<bool> visible;

    void merge(const TextProperties& other);
    friend bool operator==(const TextProperties&, const TextProperties&) = default;
};

}  // namespace nb
