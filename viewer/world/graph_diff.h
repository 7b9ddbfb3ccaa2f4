#pragma once
// A graph diff as the world receives it: views into the decoder's buffers (no copies of
// large arrays), valid only for the duration of the call that receives it. Field meanings
// and application order are those of proto/PROTOCOL.md, "Graphs".

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "viewer/world/world_types.h"

namespace nb::viewer {

enum class ElementFlag : std::uint8_t { Visible = 1, Masked = 2 };

struct VertexBlockView {
    std::uint32_t firstId = 0;
    std::span<const std::uint32_t> ids;   // empty, or one per vertex
    std::span<const double> positions;    // x, y, z per vertex
    std::vector<std::string_view> exact;  // empty, or x, y, z per vertex
    std::size_t count() const { return positions.size() / 3; }
    std::uint32_t idAt(std::size_t i) const {
        return ids.empty() ? firstId + std::uint32_t(i) : ids[i];
    }
};

struct EdgeBlockView {
    std::uint32_t firstId = 0;
    std::span<const std::uint32_t> ids;        // empty, or one per edge
    std::span<const std::uint32_t> endpoints;  // two vertex ids per edge
    std::size_t count() const { return endpoints.size() / 2; }
    std::uint32_t idAt(std::size_t i) const {
        return ids.empty() ? firstId + std::uint32_t(i) : ids[i];
    }
};

struct FaceBlockView {
    std::uint32_t firstId = 0;
    std::span<const std::uint32_t> ids;        // empty, or one per face
    std::uint32_t uniformSize = 0;             // > 0: every face has this many vertices
    std::span<const std::uint32_t> sizes;      // used when uniformSize == 0
    std::span<const std::uint32_t> vertexIds;  // concatenated cycles
    std::uint32_t firstImplicitEdgeId = 0;
    std::size_t count() const {
        if (uniformSize > 0) {
            return vertexIds.size() / uniformSize;
        }
        return sizes.size();
    }
    std::uint32_t idAt(std::size_t i) const {
        return ids.empty() ? firstId + std::uint32_t(i) : ids[i];
    }
};

struct VertexMovesView {
    std::span<const std::uint32_t> ids;
    std::span<const double> positions;    // x, y, z per id
    std::vector<std::string_view> exact;  // empty, or x, y, z per id
    // The ids of a dense block on the wire (first_id, first_id + 1, ...), written out by
    // the decoder; `ids` views them. Kept with the reused view, so its pages stay mapped.
    std::vector<std::uint32_t> denseIds;
};

struct ColorAttributeView {
    ElementKind kind = ElementKind::Vertex;
    std::span<const std::uint32_t> ids;
    std::span<const std::uint32_t> rgba;  // one per id, 0xRRGGBBAA
};

struct SizeAttributeView {
    ElementKind kind = ElementKind::Vertex;
    std::span<const std::uint32_t> ids;
    std::span<const float> values;
};

struct FlagAttributeView {
    ElementKind kind = ElementKind::Vertex;
    ElementFlag flag = ElementFlag::Visible;
    std::span<const std::uint32_t> setIds;
    std::span<const std::uint32_t> clearedIds;
};

struct LabelAttributeView {
    ElementKind kind = ElementKind::Vertex;
    std::span<const std::uint32_t> ids;
    std::vector<std::string_view> labels;  // one per id; "" removes the label
};

// What the whole update adds (all its chunks), from its first chunk; a hint for
// reserving memory, 0 = unknown. Nothing is checked against it.
struct UpdateTotalsView {
    std::uint32_t vertices = 0;
    std::uint32_t edges = 0;
    std::uint32_t faces = 0;
    std::uint32_t triangles = 0;
};

struct GraphDiffView {
    bool reset = false;
    std::uint32_t update = 0;
    bool moreFollows = false;
    UpdateTotalsView totals;
    std::span<const std::uint32_t> removedFaces;
    std::span<const std::uint32_t> removedEdges;
    std::span<const std::uint32_t> removedVertices;
    VertexBlockView addedVertices;
    EdgeBlockView addedEdges;
    FaceBlockView addedFaces;
    VertexMovesView movedVertices;
    std::vector<ColorAttributeView> colors;
    std::vector<SizeAttributeView> sizes;
    std::vector<FlagAttributeView> flags;
    std::vector<LabelAttributeView> labels;
};

}  // namespace nb::viewer
