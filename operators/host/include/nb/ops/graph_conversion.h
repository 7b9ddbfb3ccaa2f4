#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nb/graph.h"
#include "nb/mesh_properties.h"
#include "nb/ops/poly_mesh.h"

// Conversions between the geometry library's PolyMesh/PointSet and libnbclient's
// nb::Graph. Exact coordinates travel as text both ways, so nothing is rounded.
namespace nb::ops {

/// A graph for a PolyMesh: vertex i becomes VertexId(i), face k FaceId(k); exact
/// coordinates, explicit edges and colours carry over.
Graph toGraph(const PolyMesh& mesh);

/// A graph of points that follows a changing list of points: assign() changes only the
/// vertices that differ from the last list (moves, and added or removed ones at the end),
/// so a live generator whose count grows sends only the new points. Entry i of the list
/// is always the same vertex id (0, 1, ... in a new PointGraph), whatever the counts.
class PointGraph {
public:
    /// Makes the graph hold exactly the vertices of `points` (positions, exact
    /// coordinates and colours; faces and edges are ignored), in their order.
    void assign(const PolyMesh& points);
    /// Starts over with a new, empty graph.
    void clear();
    const Graph& graph() const { return _graph; }
    /// The graph, to send it (Session::updateMesh marks its changes as sent).
    Graph& graph() { return _graph; }

private:
    Graph _graph;
    std::vector<VertexId> _ids;  // list index -> vertex id, also past _count for reuse
    std::size_t _count = 0;      // entries in the graph now
};

/// The PolyMesh of a graph (vertex ids compacted in ascending order). Vertices without an
/// exact position get the exact value of their double when any vertex has an exact one,
/// so the result is all-exact or all-double. Faces and free edges carry over.
PolyMesh toPolyMesh(const Graph& graph);

/// An input mesh for an algorithm: its graph and where it sits in the world.
struct InputMesh {
    const Graph* graph = nullptr;
    MeshProperties properties;  ///< world position and scale are applied
    /// Only these vertices (empty: all of them).
    std::vector<VertexId> vertices;
};

/// The world-space points of several meshes: each vertex is scaled and translated by its
/// mesh's world scale and position, exactly (the transform's doubles are exact rationals).
/// Every point has an exact value (from the graph or from its double).
PointSet worldPoints(const std::vector<InputMesh>& meshes);

/// One graph holding every vertex, edge and face of `meshes` (their `vertices` lists are
/// ignored) in world coordinates: positions are scaled and translated by each mesh's world
/// scale and position, exactly for vertices with exact coordinates (the others stay
/// double-only). Elements keep their colours; elements without one get their mesh's
/// default colour when the mesh sets one. New ids count from 0 in the order of `meshes`.
Graph joinedGraph(const std::vector<InputMesh>& meshes);

}  // namespace nb::ops
