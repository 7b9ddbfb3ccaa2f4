#pragma once
// Colours that override the world's for some elements of a mesh, by slot: what the step of
// the history on screen created, moved or changed. Plain data (no GL), so widgets can hold
// it; SceneSync::setHighlights applies it.

#include <cstdint>
#include <unordered_map>

#include "viewer/world/world_types.h"

namespace nb::viewer::scene {

struct HighlightColor {
    std::uint8_t r = 0, g = 0, b = 0;
    friend bool operator==(const HighlightColor&, const HighlightColor&) = default;
};

struct ElementHighlight {
    std::unordered_map<Slot, HighlightColor> vertices, edges, faces;
    friend bool operator==(const ElementHighlight&, const ElementHighlight&) = default;
};

}  // namespace nb::viewer::scene
