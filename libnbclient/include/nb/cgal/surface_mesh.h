// CGAL::Surface_mesh -> nb::Graph. Opt-in: includes CGAL.
#pragma once

#include <CGAL/Surface_mesh.h>

#include "nb/cgal/exact_coordinates.h"
#include "nb/cgal/half_edge_adapter.h"

namespace nb::cgal {

/// HalfEdgeAdapter traits of a CGAL::Surface_mesh: vertices keyed by index, faces are the
/// non-border halfedge cycles, border-only edges become free edges. Removed (not yet
/// garbage-collected) elements are skipped, as Surface_mesh's ranges skip them.
template <class Point>
struct SurfaceMeshTraits {
    using Mesh = CGAL::Surface_mesh<Point>;
    const Mesh& mesh;

    template <class F>
    void forEachVertex(F f) const {
        for (auto v : mesh.vertices()) {
            f(v);
        }
    }
    template <class F>
    void forEachDart(F f) const {
        for (auto h : mesh.halfedges()) {
            f(h);
        }
    }
    std::uint64_t vertexKey(typename Mesh::Vertex_index v) const { return v.idx(); }
    std::uint64_t dartKey(typename Mesh::Halfedge_index h) const { return h.idx(); }
    adapters::VertexPosition position(typename Mesh::Vertex_index v) const {
        return position3(mesh.point(v));
    }
    auto source(typename Mesh::Halfedge_index h) const { return mesh.source(h); }
    auto target(typename Mesh::Halfedge_index h) const { return mesh.target(h); }
    auto next(typename Mesh::Halfedge_index h) const { return mesh.next(h); }
    auto twin(typename Mesh::Halfedge_index h) const { return mesh.opposite(h); }
    bool inFace(typename Mesh::Halfedge_index h) const { return !mesh.is_border(h); }
};

/// Mirrors one Surface_mesh into an nb::Graph across calls: call `update` after each change
/// and send `graph()` with Session::updateMesh; only the changes go on the wire. With an
/// exact kernel (Epeck) every coordinate is sent as exact rational text.
///
///     nb::cgal::SurfaceMeshAdapter<Epeck::Point_3> adapter;
///     adapter.update(mesh);
///     session.updateMesh(meshId, adapter.graph());
template <class Point>
class SurfaceMeshAdapter {
public:
    adapters::SyncReport update(const CGAL::Surface_mesh<Point>& mesh) {
        return _adapter.update(SurfaceMeshTraits<Point>{mesh});
    }
    const Graph& graph() const { return _adapter.graph(); }
    Graph& graph() { return _adapter.graph(); }

private:
    adapters::HalfEdgeAdapter<SurfaceMeshTraits<Point>> _adapter;
};

/// A one-shot conversion (a fresh graph; Session::updateMesh still sends only differences
/// from what the mesh showed before, by comparing element by element).
template <class Point>
Graph toGraph(const CGAL::Surface_mesh<Point>& mesh) {
    SurfaceMeshAdapter<Point> adapter;
    adapter.update(mesh);
    return std::move(adapter.graph());
}

}  // namespace nb::cgal
