#pragma once
// Colours that override the world's for some elements of a mesh, by slot: what the step of
// the history on screen created, moved or changed; and the ghosts of what it removed, drawn
// faded where they were. Plain data (no GL), so widgets can hold it; SceneSync::setHighlights
// applies it.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "viewer/world/world_types.h"

namespace nb::viewer::scene {

struct HighlightColor {
    std::uint8_t r = 0, g = 0, b = 0;
    friend bool operator==(const HighlightColor&, const HighlightColor&) = default;
};

// Elements that are gone, in their mesh's coordinates, placed like the mesh was.
struct Ghosts {
    std::vector<glm::vec3> points;     // vertices
    std::vector<glm::vec3> segments;   // two per edge
    std::vector<glm::vec3> triangles;  // three per triangle of a face
    glm::dvec3 worldPosition{0.0};
    glm::dvec3 worldScale{1.0};
    bool empty() const { return points.empty() && segments.empty() && triangles.empty(); }
    friend bool operator==(const Ghosts&, const Ghosts&) = default;
};

struct ElementHighlight {
    std::unordered_map<Slot, HighlightColor> vertices, edges, faces;
    Ghosts ghosts;
    friend bool operator==(const ElementHighlight&, const ElementHighlight&) = default;
};

}  // namespace nb::viewer::scene
