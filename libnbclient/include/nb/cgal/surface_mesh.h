/// \file
/// CGAL::Surface_mesh -> nb::Graph. Opt-in: includes CGAL.
/// \ingroup cgal_adapters
#pragma once

#include <CGAL/Surface_mesh.h>

#include "nb/cgal/exact_coordinates.h"
#include "nb/cgal/half_edge_adapter.h"

namespace nb::cgal {

/// \addtogroup cgal_adapters
/// @{

/// HalfEdgeAdapter traits of a CGAL::Surface_mesh: vertices keyed by index, faces are the
/// non-border halfedge cycles, border-only edges become free edges. Removed (not yet
/// garbage-collected) elements are skipped, as Surface_mesh's ranges skip them.
template <class Point>
struct SurfaceMeshTraits {
    /// The mesh type.
    using Mesh = CGAL::Surface_mesh<Point>;
    /// The mesh read; expects it to outlive the traits.
    const Mesh& mesh;

    /// A HalfEdgeAdapter traits member (see the concept there).
    template <class F>
    void forEachVertex(F f) const {
        for (auto v : mesh.vertices()) {
            f(v);
        }
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    template <class F>
    void forEachDart(F f) const {
        for (auto h : mesh.halfedges()) {
            f(h);
        }
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    std::uint64_t vertexKey(typename Mesh::Vertex_index v) const { return v.idx(); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    std::uint64_t dartKey(typename Mesh::Halfedge_index h) const { return h.idx(); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    adapters::VertexPosition position(typename Mesh::Vertex_index v) const {
        return position3(mesh.point(v));
    }
    /// A HalfEdgeAdapter traits member (see the concept there).
    auto source(typename Mesh::Halfedge_index h) const { return mesh.source(h); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    auto target(typename Mesh::Halfedge_index h) const { return mesh.target(h); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    auto next(typename Mesh::Halfedge_index h) const { return mesh.next(h); }
    /// A HalfEdgeAdapter traits member (see the concept there).
    auto twin(typename Mesh::Halfedge_index h) const { return mesh.opposite(h); }
    /// A HalfEdgeAdapter traits member (see the concept there).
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
    /// Mirrors the current state; returns what could not be mirrored.
    adapters::SyncReport update(const CGAL::Surface_mesh<Point>& mesh) {
        return _adapter.update(SurfaceMeshTraits<Point>{mesh});
    }
    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _adapter.graph(); }
    /// The mirrored graph, for attribute changes of your own (kept for elements that survive, see
    /// GraphSync::graph).
    Graph& graph() { return _adapter.graph(); }

private:
    adapters::HalfEdgeAdapter<SurfaceMeshTraits<Point>> _adapter;
};

/// A one-shot conversion (a fresh graph; Session::updateMesh still sends only differences
/// from what the mesh showed before, by comparing element by element). What could not be
/// mirrored (e.g. non-manifold faces) goes to `*report` when given.
template <class Point>
Graph toGraph(const CGAL::Surface_mesh<Point>& mesh, adapters::SyncReport* report = nullptr) {
    SurfaceMeshAdapter<Point> adapter;
    const adapters::SyncReport r = adapter.update(mesh);
    if (report != nullptr)
        *report = r;
    return std::move(adapter.graph());
}

/// @}

}  // namespace nb::cgal
