/// \file
/// CGAL::Polyhedron_3 -> nb::Graph. Opt-in: includes CGAL.
/// \ingroup cgal_adapters
#pragma once

#include <CGAL/Polyhedron_3.h>

#include <cstdint>

#include "nb/cgal/exact_coordinates.h"
#include "nb/cgal/half_edge_adapter.h"

namespace nb::cgal {

/// \addtogroup cgal_adapters
/// @{

/// HalfEdgeAdapter traits of a CGAL::Polyhedron_3 (any items): elements are keyed by
/// their address, which is stable while the element lives.
template <class Polyhedron>
struct PolyhedronTraits {
    /// The polyhedron read; expects it to outlive the traits.
    const Polyhedron& polyhedron;
    /// A vertex of the concept.
    using Vertex = typename Polyhedron::Vertex_const_handle;
    /// A dart of the concept.
    using Halfedge = typename Polyhedron::Halfedge_const_handle;

    /// A HalfEdgeAdapter traits member (see the concept there).
    template <class F>
    void forEachVertex(F f) const {
        for (auto v = polyhedron.vertices_begin(); v != polyhedron.vertices_end(); ++v) {
            f(Vertex(v));
        }
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    template <class F>
    void forEachDart(F f) const {
        for (auto h = polyhedron.halfedges_begin(); h != polyhedron.halfedges_end(); ++h) {
            f(Halfedge(h));
        }
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    std::uint64_t vertexKey(Vertex v) const { return reinterpret_cast<std::uintptr_t>(&*v); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    std::uint64_t dartKey(Halfedge h) const { return reinterpret_cast<std::uintptr_t>(&*h); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    adapters::VertexPosition position(Vertex v) const { return position3(v->point()); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    Vertex source(Halfedge h) const { return h->opposite()->vertex(); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    Vertex target(Halfedge h) const { return h->vertex(); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    Halfedge next(Halfedge h) const { return h->next(); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    Halfedge twin(Halfedge h) const { return h->opposite(); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    bool inFace(Halfedge h) const { return !h->is_border(); }
};

/// Mirrors one Polyhedron_3 into an nb::Graph across calls (see SurfaceMeshAdapter).
template <class Polyhedron>
class PolyhedronAdapter {
public:
    /// Mirrors the current state; returns what could not be mirrored.
    adapters::SyncReport update(const Polyhedron& polyhedron) {
        return _adapter.update(PolyhedronTraits<Polyhedron>{polyhedron});
    }
    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _adapter.graph(); }
    /// The mirrored graph, for attribute changes of your own (kept for elements that survive, see
    /// GraphSync::graph).
    Graph& graph() { return _adapter.graph(); }

private:
    adapters::HalfEdgeAdapter<PolyhedronTraits<Polyhedron>> _adapter;
};

/// The graph of `polyhedron` at once (a PolyhedronAdapter used once). What could not be
/// mirrored goes to `*report` when given.
template <class Traits, class Items, template <class, class, class> class HDS, class Alloc>
Graph toGraph(const CGAL::Polyhedron_3<Traits, Items, HDS, Alloc>& polyhedron,
              adapters::SyncReport* report = nullptr) {
    PolyhedronAdapter<CGAL::Polyhedron_3<Traits, Items, HDS, Alloc>> adapter;
    const adapters::SyncReport r = adapter.update(polyhedron);
    if (report != nullptr)
        *report = r;
    return std::move(adapter.graph());
}

/// @}

}  // namespace nb::cgal
