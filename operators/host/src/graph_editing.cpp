#include "nb/ops/graph_editing.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "nb/error.h"

namespace nb::ops {
namespace {

struct SavedFace {
    std::vector<VertexId> cycle;
    std::optional<Color> color;
};

// The cycle with v replaced by u, split at u into simple cycles (u twice in a row counts
// once); the pieces of fewer than 3 vertices are left out and counted in `collapsed`.
std::vector<std::vector<VertexId>> mergedCycles(const std::vector<VertexId>& cycle, VertexId u,
                                                VertexId v, std::size_t& collapsed) {
    std::vector<VertexId> replaced;
    for (VertexId w : cycle) {
        const VertexId x = w == v ? u : w;
        if (replaced.empty() || replaced.back() != x) {
            replaced.push_back(x);
        }
    }
    while (replaced.size() > 1 && replaced.front() == replaced.back()) {
        replaced.pop_back();
    }
    // Rotate so that the cycle starts at u, then cut before every further u.
    const auto first = std::find(replaced.begin(), replaced.end(), u);
    std::rotate(replaced.begin(), first, replaced.end());
    std::vector<std::vector<VertexId>> pieces;
    for (VertexId w : replaced) {
        if (w == u) {
            pieces.emplace_back();
        }
        pieces.back().push_back(w);
    }
    std::vector<std::vector<VertexId>> kept;
    for (auto& piece : pieces) {
        if (piece.size() >= 3) {
            kept.push_back(std::move(piece));
        } else {
            ++collapsed;
        }
    }
    return kept;
}

}  // namespace

MergeOutcome mergeVertices(Graph& graph, VertexId keep, VertexId remove) {
    if (keep == remove || !graph.contains(keep) || !graph.contains(remove)) {
        throw Exception(Error{ErrorCode::InvalidArgument,
                              "mergeVertices expects two distinct vertices of the graph",
                              {},
                              0});
    }
    const VertexId u = keep;
    const VertexId v = remove;
    MergeOutcome outcome;
    // The faces around v, saved and removed: they come back with u in place of v.
    std::vector<SavedFace> faces;
    for (FaceId f : graph.faces()) {
        const auto cycle = graph.faceVertices(f);
        if (std::find(cycle.begin(), cycle.end(), v) != cycle.end()) {
            faces.push_back({std::vector<VertexId>(cycle.begin(), cycle.end()), graph.color(f)});
            graph.removeFace(f);
        }
    }
    // Edges u-w for w in adj(v) \ adj(u), oriented like v's edges.
    struct NewEdge {
        VertexId from, to;
        std::optional<Color> color;
        std::optional<float> size;
    };
    std::vector<NewEdge> added;
    for (EdgeId e : graph.incidentEdges(v)) {
        const auto ends = graph.endpoints(e);
        const VertexId w = ends[0] == v ? ends[1] : ends[0];
        if (w == u || graph.findEdge(u, w)) {
            continue;
        }
        added.push_back(
            {ends[0] == v ? u : w, ends[0] == v ? w : u, graph.color(e), graph.size(e)});
    }
    graph.removeVertex(v);
    for (const NewEdge& n : added) {
        const EdgeId e = graph.addEdge(n.from, n.to);
        if (n.color) {
            graph.setColor(e, *n.color);
        }
        if (n.size) {
            graph.setSize(e, *n.size);
        }
    }
    outcome.edgesAdded = added.size();
    for (const SavedFace& face : faces) {
        for (const auto& cycle : mergedCycles(face.cycle, u, v, outcome.facesCollapsed)) {
            auto f = graph.tryAddFace(cycle);
            if (!f) {
                ++outcome.facesDropped;
                continue;
            }
            ++outcome.facesKept;
            if (face.color) {
                graph.setColor(f.value(), *face.color);
            }
        }
    }
    return outcome;
}

}  // namespace nb::ops
