// CGAL::Polyhedron_3 -> nb::Graph. Opt-in: includes CGAL.
#pragma once

#include <CGAL/Polyhedron_3.h>

#include <cstdint>

#include "nb/cgal/exact_coordinates.h"
#include "nb/cgal/half_edge_adapter.h"

namespace nb::cgal {

/// HalfEdgeAdapter traits of a CGAL::Polyhedron_3 (any items): elements are keyed by
/// their address, which is stable while the element lives.
template <class Polyhedron>
struct PolyhedronTraits {
    const Polyhedron& polyhedron;
    using Vertex = typename Polyhedron::Vertex_const_handle;
    using Halfedge = typename Polyhedron::Halfedge_const_handle;

    template <class F>
    void forEachVertex(F f) const {
        for (auto v = polyhedron.vertices_begin(); v != polyhedron.vertices_end(); ++v) {
            f(Vertex(v));
        }
    }
    template <class F>
    void forEachDart(F f) const {
        for (auto h = polyhedron.halfedges_begin(); h != polyhedron.halfedges_end(); ++h) {
            f(Halfedge(h));
        }
    }
    std::uint64_t vertexKey(Vertex v) const { return reinterpret_cast<std::uintptr_t>(&*v); }
    std::uint64_t dartKey(Halfedge h) const { return reinterpret_cast<std::uintptr_t>(&*h); }
    adapters::VertexPosition position(Vertex v) const { return position3(v->point()); }
    Vertex source(Halfedge h) const { return h->opposite()->vertex(); }
    Vertex target(Halfedge h) const { return h->vertex(); }
    Halfedge next(Halfedge h) const { return h->next(); }
    Halfedge twin(Halfedge h) const { return h->opposite(); }
    bool inFace(Halfedge h) const { return !h->is_border(); }
};

/// Mirrors one Polyhedron_3 into an nb::Graph across calls (see SurfaceMeshAdapter).
template <class Polyhedron>
class PolyhedronAdapter {
public:
    adapters::SyncReport update(const Polyhedron& polyhedron) {
        return _adapter.update(PolyhedronTraits<Polyhedron>{polyhedron});
    }
    const Graph& graph() const { return _adapter.graph(); }
    Graph& graph() { return _adapter.graph(); }

private:
    adapters::HalfEdgeAdapter<PolyhedronTraits<Polyhedron>> _adapter;
};

template <class Traits, class Items, template <class, class, class> class HDS, class Alloc>
Graph toGraph(const CGAL::Polyhedron_3<Traits, Items, HDS, Alloc>& polyhedron) {
    PolyhedronAdapter<CGAL::Polyhedron_3<Traits, Items, HDS, Alloc>> adapter;
    adapter.update(polyhedron);
    return std::move(adapter.graph());
}

}  // namespace nb::cgal
