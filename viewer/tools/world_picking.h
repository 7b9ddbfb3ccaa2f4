#pragma once

#include "viewer/world/world.h"
#include "viewer/world/world_position.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>

namespace nb::viewer::tools {

/// What a click hit: a mesh, and the vertex under the cursor when one is drawn there.
struct WorldPick {
    MeshKey mesh;
    std::optional<VertexId> vertex;
};

/// The projection of the view being clicked.
struct PickView {
    glm::mat4 clipFromWorld{1.0f};
    glm::ivec2 viewportPx{1, 1};
    glm::vec3 viewDirection{0.0f, 0.0f, -1.0f};  ///< the camera's forward axis, unit length
    bool operator==(const PickView&) const = default;
};

/// What is drawn under `cursorPx` (pixels from the top-left corner): the nearest vertex
/// drawn within `vertexRadiusPx` of the cursor (meshes that show vertices, or have no
/// faces), unless a face lies in front of it, else the nearest face the cursor's ray
/// hits. Hidden and fully transparent meshes are not picked. Costs one pass over the
/// visible meshes' vertices and triangles.
std::optional<WorldPick> pickWorld(const World& world, const PickView& view, glm::vec2 cursorPx,
                                   float vertexRadiusPx = 8.0f);

/// pickWorld() that remembers its last answer. The render view hands one click to more
/// than one tool (the selection, and the active operator's Event.mouse), and each pick is
/// a pass over the visible meshes; asked again for the same world revision, view and
/// cursor, the picker answers from memory. Not thread-safe.
class WorldPicker {
public:
    std::optional<WorldPick> pick(const World& world, const PickView& view, glm::vec2 cursorPx);
    /// Passes over the world made so far (each pick() the memory could not answer).
    std::uint64_t passes() const { return _passes; }

private:
    struct Question {
        const World* world = nullptr;
        std::uint64_t revision = 0;
        PickView view;
        glm::vec2 cursorPx{0.0f};
        bool operator==(const Question&) const = default;
    };
    std::optional<Question> _question;
    std::optional<WorldPick> _answer;
    std::uint64_t _passes = 0;
};

/// The vertex of `mesh` drawn nearest to `cursorPx` within `radiusPx` (the one nearer the
/// eye among equally near ones), whatever is drawn in front of it.
std::optional<VertexId> pickVertexOf(const Mesh& mesh, const PickView& view, glm::vec2 cursorPx,
                                     float radiusPx = 8.0f);

}  // namespace nb::viewer::tools
