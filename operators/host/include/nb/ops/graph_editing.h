#pragma once

#include <cstddef>

#include "nb/graph.h"

// Edits of one nb::Graph that the editing operators make (Vertex > Merge Vertices). They
// change the graph in place, so element ids that survive stay the same and a session
// sends only what changed.
namespace nb::ops {

/// What mergeVertices() did.
struct MergeOutcome {
    std::size_t edgesAdded = 0;      ///< edges u-w for w in adj(v) \ adj(u)
    std::size_t facesKept = 0;       ///< faces of v that live on with u in place of v
    std::size_t facesCollapsed = 0;  ///< faces of v left with fewer than 3 vertices
    std::size_t facesDropped = 0;    ///< faces that would use a directed edge twice
};

/// Merges vertex `remove` (v) into vertex `keep` (u), as the 2015 tool defines it: adds an
/// edge u-w for every w in adj(v) \ adj(u), then removes v, keeping the faces incident to
/// v with u in place of v. u keeps its position (exact or not) and attributes. A face that
/// contained the edge u-v loses one corner and is dropped when fewer than 3 remain; a face
/// that held u and v apart is split at u into its cycles of 3 or more vertices; a face
/// whose new cycle would reuse a directed edge another face already uses (a non-manifold
/// result) is dropped and counted. Face colours carry over; new edges take v's edge
/// colours. Expects u != v, both in `graph`; throws nb::Exception otherwise.
MergeOutcome mergeVertices(Graph& graph, VertexId keep, VertexId remove);

}  // namespace nb::ops
