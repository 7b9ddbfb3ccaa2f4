// detail::GraphDelta: which elements of a graph changed, by id -- the step between
// change tracking (or comparison) and the wire encoder.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "nb/graph.h"

namespace nb::detail {

/// The elements to send to turn the viewer's copy (the session's mirror) into the
/// current graph. Lists are ascending ids. Added elements are sent whole (with their
/// non-default attributes); the attribute lists name changed attributes of elements that
/// were not added. `reset` sends everything and clears the viewer's graph first.
struct GraphDelta {
    bool reset = false;
    std::vector<std::uint32_t> removedFaces, removedEdges, removedVertices;
    std::vector<std::uint32_t> addedVertices, addedEdges, addedFaces;
    std::vector<std::uint32_t> movedVertices;
    // index 0 vertices, 1 edges, 2 faces
    std::array<std::vector<std::uint32_t>, 3> colors, sizes, flags, labels;

    bool empty() const;
    std::size_t changeCount() const;
};

/// The delta recorded by `graph`'s change journal (O(changes)). Expects the journal to
/// be relative to the mirror (the session checks uid and epoch).
GraphDelta deltaFromJournal(const Graph& graph);
/// Everything in `graph`, with reset.
GraphDelta fullDelta(const Graph& graph);
/// The delta between `mirror` and `graph` by comparing every element (O(size)).
GraphDelta deltaByComparison(const Graph& mirror, const Graph& graph);

/// Makes `mirror` equal to `graph` where `delta` says they differ (O(changes)).
void applyDelta(Graph& mirror, const Graph& graph, const GraphDelta& delta);

/// Validates what `delta` would send from `graph`: finite positions, sizes.
Result<void> validateDelta(const Graph& graph, const GraphDelta& delta);

}  // namespace nb::detail
