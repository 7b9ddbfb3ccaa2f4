// Library-internal access to nb::Graph's storage and change journal.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nb/graph.h"

namespace nb::detail {

/// Bits of the per-element change journal. An element's bits say how it differs from
/// the graph as it was last sent: `kAdded` (did not exist then; send it whole),
/// `kRemoved` (existed then, removed since; with kAdded: replaced by a new element of the
/// same id), or which attributes changed. `kInList` marks ids already in the dirty list.
enum DirtyBit : std::uint8_t {
    kAdded = 1,
    kRemoved = 2,
    kMoved = 4,
    kColorChanged = 8,
    kSizeChanged = 16,
    kFlagsChanged = 32,
    kLabelChanged = 64,
    kInList = 128,
};
inline constexpr std::uint8_t kChangeBits = 0x7f;
inline constexpr std::uint32_t kNoFace = 0xffffffffu;

/// The encoder, decoder and session mirror read and write graphs through this class; it
/// is the only friend of nb::Graph.
class GraphAccess {
public:
    static std::uint64_t uid(const Graph& g) { return g._uid; }
    static std::uint64_t epoch(const Graph& g) { return g._epoch; }
    static bool resetPending(const Graph& g) { return g._resetPending; }

    static std::span<const std::uint32_t> dirtyVertices(const Graph& g) { return g._vDirtyList; }
    static std::span<const std::uint32_t> dirtyEdges(const Graph& g) { return g._eDirtyList; }
    static std::span<const std::uint32_t> dirtyFaces(const Graph& g) { return g._fDirtyList; }
    static std::uint8_t vertexDirty(const Graph& g, std::uint32_t id) { return g._vDirty[id]; }
    static std::uint8_t edgeDirty(const Graph& g, std::uint32_t id) { return g._eDirty[id]; }
    static std::uint8_t faceDirty(const Graph& g, std::uint32_t id) { return g._fDirty[id]; }

    /// Marks every change as sent: the journal starts again from the current state.
    static void consumeChanges(Graph& g);

    // Raw element data (ids must be below the bounds).
    static bool vertexAlive(const Graph& g, std::uint32_t id) {
        return id < g._vFlags.size() && (g._vFlags[id] & Graph::kAlive);
    }
    static bool edgeAlive(const Graph& g, std::uint32_t id) {
        return id < g._eFlags.size() && (g._eFlags[id] & Graph::kAlive);
    }
    static bool faceAlive(const Graph& g, std::uint32_t id) {
        return id < g._fFlags.size() && (g._fFlags[id] & Graph::kAlive);
    }
    static const Vec3& position(const Graph& g, std::uint32_t id) { return g._vPos[id]; }
    static const ExactPoint3* exact(const Graph& g, std::uint32_t id) {
        std::uint32_t slot = g._vExact[id];
        return slot == Graph::kNone ? nullptr : &g._exact[slot];
    }
    static std::array<VertexId, 2> ends(const Graph& g, std::uint32_t edge) {
        return g._eEnds[edge];
    }
    static std::array<std::uint32_t, 2> edgeFaces(const Graph& g, std::uint32_t edge) {
        return g._eFaces[edge];
    }
    static std::span<const VertexId> cycle(const Graph& g, std::uint32_t face) {
        return {g._cyclePool.data() + g._fStart[face], g._fSize[face]};
    }
    /// Element flags in Graph's private encoding; use the helpers below.
    static std::uint8_t vertexFlags(const Graph& g, std::uint32_t id) { return g._vFlags[id]; }
    static std::uint8_t edgeFlags(const Graph& g, std::uint32_t id) { return g._eFlags[id]; }
    static std::uint8_t faceFlags(const Graph& g, std::uint32_t id) { return g._fFlags[id]; }
    static bool hasColor(std::uint8_t flags) { return flags & Graph::kHasColor; }
    static bool hasSize(std::uint8_t flags) { return flags & Graph::kHasSize; }
    static bool visible(std::uint8_t flags) { return flags & Graph::kVisible; }
    static bool masked(std::uint8_t flags) { return flags & Graph::kMasked; }
    static std::uint32_t vertexColor(const Graph& g, std::uint32_t id) { return g._vColor[id]; }
    static std::uint32_t edgeColor(const Graph& g, std::uint32_t id) { return g._eColor[id]; }
    static std::uint32_t faceColor(const Graph& g, std::uint32_t id) { return g._fColor[id]; }
    static float vertexSize(const Graph& g, std::uint32_t id) { return g._vSize[id]; }
    static float edgeSize(const Graph& g, std::uint32_t id) { return g._eSize[id]; }
    /// kind: 0 vertex, 1 edge, 2 face.
    static const std::string* label(const Graph& g, int kind, std::uint32_t id) {
        const auto& map = g._labels[kind];
        auto it = map.find(id);
        return it == map.end() ? nullptr : &it->second;
    }

    /// Makes room for vertex ids below `bound` and `count` new vertices, so a decoder
    /// that knows a block's size allocates once instead of growing per vertex.
    static void reserveVertices(Graph& g, std::size_t bound, std::size_t count) {
        g._vPos.reserve(bound);
        g._vExact.reserve(bound);
        g._vColor.reserve(bound);
        g._vSize.reserve(bound);
        g._vFlags.reserve(bound);
        g._vEdges.reserve(bound);
        g._vDirty.reserve(bound);
        g._vDirtyList.reserve(g._vDirtyList.size() + count);
    }

    /// Adds vertices first, first + 1, ... with the finite double positions `xyz` (three
    /// per vertex), exactly as insertVertex would one by one, but with every array sized
    /// once: how a snapshot of a large point set decodes. Expects no vertex id at or above
    /// `first` (first >= vertexIdBound()) and first + count below the invalid id.
    static void appendVertices(Graph& g, std::uint32_t first, std::span<const double> xyz);

    /// Sets colour bits directly (0xRRGGBBAA) -- the decoder receives 8-bit colours.
    static void setVertexRgba(Graph& g, std::uint32_t id, std::uint32_t rgba);
    static void setEdgeRgba(Graph& g, std::uint32_t id, std::uint32_t rgba);
    static void setFaceRgba(Graph& g, std::uint32_t id, std::uint32_t rgba);

    /// Makes `target`'s element `id` equal to `source`'s (adding, replacing or removing
    /// it; for a vertex alive in both, only its position). Used to keep a session's
    /// mirror equal to what the viewer has, in O(changes).
    static void copyVertex(Graph& target, const Graph& source, std::uint32_t id);
    static void copyEdge(Graph& target, const Graph& source, std::uint32_t id);
    static void copyFace(Graph& target, const Graph& source, std::uint32_t id);
    /// Copies the non-structural attributes (colour, size, flags, label) of a live element.
    static void copyVertexAttributes(Graph& target, const Graph& source, std::uint32_t id);
    static void copyEdgeAttributes(Graph& target, const Graph& source, std::uint32_t id);
    static void copyFaceAttributes(Graph& target, const Graph& source, std::uint32_t id);
};

}  // namespace nb::detail
