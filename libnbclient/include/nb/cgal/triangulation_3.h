/// \file
/// CGAL 3-D triangulations -> nb::Graph (cells as tetrahedra). Opt-in: includes CGAL.
/// \ingroup cgal_adapters
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>

#include "nb/cgal/exact_coordinates.h"
#include "nb/cgal/graph_sync.h"

namespace nb::cgal {

/// \addtogroup cgal_adapters
/// @{

/// What a Triangulation3Adapter draws of a 3-D triangulation.
enum class Triangulation3Mode : std::uint8_t {
    /// Every finite cell is its own closed tetrahedron with its own four vertices (the
    /// faces of neighbouring cells would otherwise share directed edges), optionally
    /// shrunk toward its centroid ("exploded simplices").
    Cells,
    /// The finite vertices and edges only, shared (a wireframe of the whole complex).
    Edges,
};

/// Mirrors a CGAL 3-D triangulation (Triangulation_3, Delaunay_triangulation_3, ...).
/// In Cells mode, cell vertices are keyed by (cell address, corner), so an unchanged cell
/// keeps its ids across updates; `shrink` in [0, 1) moves each corner toward the cell's
/// centroid by that fraction, computed in the kernel (exact with Epeck). Lower-dimensional
/// triangulations (coplanar or collinear points) show their finite edges.
template <class Triangulation>
class Triangulation3Adapter {
public:
    /// An adapter drawing `mode`, cells shrunk by `shrink` in [0, 1).
    explicit Triangulation3Adapter(Triangulation3Mode mode = Triangulation3Mode::Cells,
                                   double shrink = 0.0)
        : _mode(mode), _shrink(shrink) {}

    /// Sets the shrink fraction in [0, 1) for later updates.
    void setShrink(double shrink) { _shrink = shrink; }
    /// In Cells mode, whether the cells' corner vertices are drawn (default true). Hidden
    /// corners leave the tetrahedra's faces and edges, so the triangulation's own points
    /// (e.g. a separate point mesh, or an Edges-mode adapter) are not covered by the
    /// shrunk copies; applies from the next update.
    void setCornersVisible(bool visible) { _cornersVisible = visible; }

    /// Without colours: the mesh's default face colour.
    adapters::SyncReport update(const Triangulation& t) {
        return update(t, [](typename Triangulation::Cell_handle) -> std::optional<Color> {
            return std::nullopt;
        });
    }

    /// In Cells mode, `cellColor(cell)` gives each finite cell's colour (its four faces),
    /// or nullopt for the default: e.g. the cells an insertion made in a highlight colour.
    template <class CellColor>
    adapters::SyncReport update(const Triangulation& t, CellColor&& cellColor) {
        using FT = typename Triangulation::Geom_traits::FT;
        _sync.begin();
        if (_mode == Triangulation3Mode::Cells && t.dimension() == 3) {
            // Corner triples of the four facets, counter-clockwise seen from outside a
            // positively oriented cell (CGAL orients finite cells positively).
            static constexpr std::array<std::array<int, 3>, 4> kFacets = {
                {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};
            const FT keep = FT(1) - FT(_shrink);
            for (auto c = t.finite_cells_begin(); c != t.finite_cells_end(); ++c) {
                const auto base = reinterpret_cast<std::uintptr_t>(&*c);
                const auto centroid = CGAL::centroid(c->vertex(0)->point(), c->vertex(1)->point(),
                                                     c->vertex(2)->point(), c->vertex(3)->point());
                std::array<VertexId, 4> corner;
                for (int i = 0; i < 4; ++i) {
                    const auto& p = c->vertex(i)->point();
                    // base is at least 8-aligned: base + i is unique per corner.
                    corner[i] =
                        _sync.vertex(base + static_cast<std::uintptr_t>(i),
                                     _shrink == 0.0 ? position3(p)
                                                    : position3(centroid + (p - centroid) * keep));
                    // Only a change of visibility marks the vertex (a small diff).
                    if (_sync.graph().isVisible(corner[i]) != _cornersVisible)
                        _sync.graph().setVisible(corner[i], _cornersVisible);
                }
                const std::optional<Color> color = cellColor(c);
                for (const auto& f : kFacets) {
                    _sync.face({corner[f[0]], corner[f[1]], corner[f[2]]}, color);
                }
            }
            return _sync.end();
        }
        std::unordered_map<std::uintptr_t, VertexId> ids;
        for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) {
            const auto key = reinterpret_cast<std::uintptr_t>(&*v);
            ids[key] = _sync.vertex(key, position3(v->point()));
        }
        for (auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e) {
            const auto c = e->first;
            _sync.edge(ids.at(reinterpret_cast<std::uintptr_t>(&*c->vertex(e->second))),
                       ids.at(reinterpret_cast<std::uintptr_t>(&*c->vertex(e->third))));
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
    Triangulation3Mode _mode;
    double _shrink;
    bool _cornersVisible = true;
};

/// The graph of `t` at once (a Triangulation3Adapter of `mode` and `shrink` used once).
/// What could not be mirrored goes to `*report` when given.
template <class Triangulation>
Graph triangulation3ToGraph(const Triangulation& t,
                            Triangulation3Mode mode = Triangulation3Mode::Cells,
                            double shrink = 0.0, adapters::SyncReport* report = nullptr) {
    Triangulation3Adapter<Triangulation> adapter(mode, shrink);
    const adapters::SyncReport r = adapter.update(t);
    if (report != nullptr)
        *report = r;
    return std::move(adapter.graph());
}

/// @}

}  // namespace nb::cgal
