#pragma once
// The inverse of a graph diff, recorded while the diff is applied, so the history can
// step back through it in O(change) instead of rebuilding the world.
//
// before() reads what the diff will remove or overwrite (positions and exact text of
// moved vertices, the elements removed with their attributes, the old attributes of
// existing elements), after() completes it with the edges the added faces created and
// checks that nothing went that the diff did not name. A diff is not inverted when that
// cannot be exact: a reset, a removal that took more elements with it (a vertex's edges,
// an edge's faces) than the diff lists, or an attribute given to an existing element that
// had none of its own (the protocol has no "back to the mesh default").

#include <cstdint>
#include <string>
#include <vector>

#include "viewer/world/graph_diff.h"
#include "viewer/world/mesh_graph.h"

namespace nb::viewer {

// A graph diff that owns its arrays (GraphDiffView points into them).
struct OwnedGraphDiff {
    std::vector<std::uint32_t> removedFaces, removedEdges, removedVertices;
    std::vector<std::uint32_t> vertexIds;
    std::vector<double> positions;
    std::vector<std::string> exact;  // empty, or three per vertex ("" x 3 = none)
    std::vector<std::uint32_t> edgeIds, endpoints;
    std::vector<std::uint32_t> faceIds, faceSizes, faceVertices;
    std::uint32_t firstImplicitEdgeId = 0;
    std::vector<std::uint32_t> moveIds;
    std::vector<double> movePositions;
    std::vector<std::string> moveExact;  // empty, or three per moved vertex
    struct Colors {
        ElementKind kind;
        std::vector<std::uint32_t> ids, rgba;
    };
    struct Sizes {
        ElementKind kind;
        std::vector<std::uint32_t> ids;
        std::vector<float> values;
    };
    struct Flags {
        ElementKind kind;
        ElementFlag flag;
        std::vector<std::uint32_t> set, cleared;
    };
    struct Labels {
        ElementKind kind;
        std::vector<std::uint32_t> ids;
        std::vector<std::string> labels;
    };
    std::vector<Colors> colors;
    std::vector<Sizes> sizes;
    std::vector<Flags> flags;
    std::vector<Labels> labels;

    // Valid while this diff is neither changed nor moved.
    GraphDiffView view() const;
};

class GraphDiffInverter {
public:
    // Reads `graph` before `diff` applies. False: the diff cannot be inverted exactly.
    bool before(const MeshGraph& graph, const GraphDiffView& diff);
    // Reads `graph` after the diff applied and appends the diffs that undo it, in the
    // order to apply them. False: it cannot be inverted exactly after all.
    bool after(const MeshGraph& graph, std::vector<OwnedGraphDiff>& out);

private:
    struct Counts {
        std::size_t vertices = 0, edges = 0, faces = 0;
    };
    OwnedGraphDiff _undo;        // removals of what was added, and the restorations
    OwnedGraphDiff _exactMoves;  // moves back to exact coordinates (a separate block)
    Counts _expected;            // after the diff, unless a removal took more with it
    std::vector<std::uint32_t> _addedEdgeIds;
    std::vector<std::uint32_t> _implicitCandidates;  // ids the added faces may create
    std::vector<bool> _candidateExisted;
};

}  // namespace nb::viewer
