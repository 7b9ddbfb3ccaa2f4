// Graph deltas to GraphDiff frames, and GraphDiff frames back to graphs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "graph_delta.h"
#include "nb/graph.h"
#include "nb/result.h"

namespace nubuck::v1 {
class GraphDiff;
}

namespace nb::detail {

/// The chunk target of PROTOCOL.md: larger updates are split into several GraphDiffs.
inline constexpr std::size_t kGraphChunkTargetBytes = 4u << 20;

/// Moves of at least this many contiguous ids go as a dense block (first_id, no ids) to
/// viewers of protocol 1.1 and later.
inline constexpr std::size_t kDenseMovesMinVertices = 16;

/// Encodes `delta` of `graph` as envelope bodies (serialized `Envelope{graph_diff}`
/// without session and seq), chunked near `chunkTargetBytes`, all with update number
/// `update`. Implicit edges follow PROTOCOL.md: an added edge goes implicitly (as
/// first_implicit_edge_id + k of its face block) when its id and orientation match what
/// the viewer will create, and explicitly in added_edges otherwise. `denseMoves`: the
/// viewer takes dense move blocks (protocol 1.1).
std::vector<std::string> encodeGraphDelta(const Graph& graph, const GraphDelta& delta,
                                          std::uint32_t mesh, std::uint32_t update,
                                          std::size_t chunkTargetBytes = kGraphChunkTargetBytes,
                                          bool denseMoves = false);

/// Applies one GraphDiff to `graph` with the viewer's rules (order, implicit edges).
/// On error (unknown or duplicate ids, bad counts, non-finite values, bad exact text)
/// `graph` is unchanged and the error names the offending field.
Result<void> applyGraphDiff(Graph& graph, const nubuck::v1::GraphDiff& diff);

}  // namespace nb::detail
