/// \file
/// CGAL 2-D triangulations (Delaunay, constrained, ...) -> plane nb::Graph. Opt-in.
/// \ingroup cgal_adapters
#pragma once

#include <cstdint>
#include <unordered_map>

#include "nb/cgal/exact_coordinates.h"
#include "nb/cgal/graph_sync.h"

namespace nb::cgal {

/// \addtogroup cgal_adapters
/// @{

/// Mirrors a CGAL 2-D triangulation as a plane graph in z = 0: its finite vertices, its
/// finite triangles (counter-clockwise seen from +z) and, for a 1-dimensional
/// triangulation (collinear points), its edges. Vertices are keyed by handle address, so
/// inserting a point into a Delaunay triangulation and updating sends the new vertex and
/// the changed triangles only.
template <class Triangulation>
class Triangulation2Adapter {
public:
    /// Mirrors the current state; returns what could not be mirrored.
    adapters::SyncReport update(const Triangulation& t) {
        _sync.begin();
        std::unordered_map<std::uintptr_t, VertexId> ids;
        for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) {
            const auto key = reinterpret_cast<std::uintptr_t>(&*v);
            ids[key] = _sync.vertex(key, position2(v->point()));
        }
        auto id = [&](auto v) { return ids.at(reinterpret_cast<std::uintptr_t>(&*v)); };
        if (t.dimension() == 2) {
            for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
                _sync.face({id(f->vertex(0)), id(f->vertex(1)), id(f->vertex(2))});
            }
        } else if (t.dimension() == 1) {
            for (auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e) {
                const auto f = e->first;
                _sync.edge(id(f->vertex(f->cw(e->second))), id(f->vertex(f->ccw(e->second))));
            }
        }
        return _sync.end();
    }
    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _sync.graph(); }
    /// The mirrored graph, for attribute changes of your own (kept for elements that survive, see
    /// GraphSync::graph).
    Graph& graph() { return _sync.graph(); }

private:
    adapters::GraphSync _sync;
};

/// The graph of `t` at once (a Triangulation2Adapter used once). What could not be
/// mirrored goes to `*report` when given.
template <class Triangulation>
Graph triangulation2ToGraph(const Triangulation& t, adapters::SyncReport* report = nullptr) {
    Triangulation2Adapter<Triangulation> adapter;
    const adapters::SyncReport r = adapter.update(t);
    if (report != nullptr)
        *report = r;
    return std::move(adapter.graph());
}

/// @}

}  // namespace nb::cgal
