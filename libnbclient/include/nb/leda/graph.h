/// \file
/// LEDA GRAPH<d3_rat_point, int> -> nb::Graph. Opt-in: includes LEDA (commercial; built only
/// when LEDA is found). A thin traits layer over nb::adapters::HalfEdgeAdapter, which the
/// CGAL Surface_mesh and Polyhedron_3 adapters share and the adapter tests exercise.
/// \ingroup leda_adapters
#pragma once

#include <LEDA/graph/graph.h>

#include <cstdint>

#include "nb/cgal/half_edge_adapter.h"
#include "nb/leda/rat_point.h"

namespace nb::leda {

/// \addtogroup leda_adapters
/// @{

/// HalfEdgeAdapter traits of a LEDA GRAPH whose nodes carry d3_rat_points. When the graph
/// is a map (every edge has a reversal, as for LEDA's polyhedra and planar maps), each
/// face cycle (LEDA's face_cycle_succ) becomes a face; edges without a reversal become
/// free edges. Nodes and edges are keyed by LEDA's index(), stable while they live.
template <class EdgeInfo = int>
struct GraphTraits {
    /// The graph read; expects it to outlive the traits.
    const ::leda::GRAPH<::leda::d3_rat_point, EdgeInfo>& graph;

    /// A HalfEdgeAdapter traits member (see the concept there).
    template <class F>
    void forEachVertex(F f) const {
        ::leda::node v;
        forall_nodes(v, graph) {
            f(v);
        }
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    template <class F>
    void forEachDart(F f) const {
        ::leda::edge e;
        forall_edges(e, graph) {
            f(e);
        }
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    std::uint64_t vertexKey(::leda::node v) const {
        return static_cast<std::uint64_t>(graph.index(v));
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    std::uint64_t dartKey(::leda::edge e) const {
        return static_cast<std::uint64_t>(graph.index(e));
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    adapters::VertexPosition position(::leda::node v) const { return leda::position(graph[v]); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    ::leda::node source(::leda::edge e) const { return graph.source(e); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    ::leda::node target(::leda::edge e) const { return graph.target(e); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    ::leda::edge next(::leda::edge e) const { return graph.face_cycle_succ(e); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    ::leda::edge twin(::leda::edge e) const {
        const ::leda::edge r = graph.reversal(e);
        return r == nil ? e : r;
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    bool inFace(::leda::edge e) const { return graph.reversal(e) != nil; }
};

/// Mirrors a LEDA GRAPH<d3_rat_point, int> into an nb::Graph across calls; exact
/// coordinates go on the wire exactly.
template <class EdgeInfo = int>
class GraphAdapter {
public:
    /// Mirrors the current state; returns what could not be mirrored.
    adapters::SyncReport update(const ::leda::GRAPH<::leda::d3_rat_point, EdgeInfo>& g) {
        return _adapter.update(GraphTraits<EdgeInfo>{g});
    }
    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _adapter.graph(); }
    /// The mirrored graph, for attribute changes of your own (kept for elements that survive, see
    /// GraphSync::graph).
    Graph& graph() { return _adapter.graph(); }

private:
    adapters::HalfEdgeAdapter<GraphTraits<EdgeInfo>> _adapter;
};

/// The graph of `g` at once (a GraphAdapter used once).
template <class EdgeInfo>
Graph toGraph(const ::leda::GRAPH<::leda::d3_rat_point, EdgeInfo>& g) {
    GraphAdapter<EdgeInfo> adapter;
    adapter.update(g);
    return std::move(adapter.graph());
}

/// @}

}  // namespace nb::leda
