/// \file
/// Bounded 2-D Voronoi diagrams (from a CGAL Delaunay triangulation) -> nb::Graph. Opt-in.
/// \ingroup cgal_adapters
#pragma once

#include <cmath>
#include <functional>
#include <map>

#include "nb/cgal/exact_coordinates.h"
#include "nb/cgal/graph_sync.h"
#include "nb/cgal/voronoi_cells.h"

namespace nb::cgal {

/// \addtogroup cgal_adapters
/// @{

/// Mirrors the Voronoi diagram of a Delaunay triangulation, clipped to a box, in z = 0:
/// one face per site, coloured per cell (the colour follows the site across updates).
/// With Epeck every Voronoi vertex is exact. Vertices are keyed by their coordinates, so
/// a vertex that stays put across an update keeps its id and moving one site changes only
/// the cells around it.
template <class Delaunay>
class Voronoi2Adapter {
public:
    /// The clipping rectangle.
    using Box = CGAL::Iso_rectangle_2<typename Delaunay::Geom_traits>;

    /// Clips to the sites' bounding box enlarged by `marginFraction` of its larger side.
    explicit Voronoi2Adapter(double marginFraction = 0.25) : _margin(marginFraction) {}
    /// Clips to a fixed box (keeps the outer vertices still while sites move).
    void setBox(const Box& box) { _box = box; }

    /// Mirrors the current state; returns what could not be mirrored.
    adapters::SyncReport update(const Delaunay& dt) {
        _sync.begin();
        if (dt.number_of_vertices() == 0) {
            return _sync.end();
        }
        const Box box = _box ? *_box : voronoiBox(dt, _margin);
        const auto cells = voronoiCells(dt, box);
        KeyMap keys(&Voronoi2Adapter::lessXy);
        std::vector<VertexId> ids;
        for (const auto& p : cells.vertices) {
            auto old = _keys.find(p);
            const std::uint64_t key = old != _keys.end() ? old->second : _nextKey++;
            keys.emplace(p, key);
            ids.push_back(_sync.vertex(key, position2(p)));
        }
        _keys = std::move(keys);
        std::map<std::uintptr_t, std::uint32_t> colors;
        for (std::size_t k = 0; k < cells.cells.size(); ++k) {
            std::vector<VertexId> cycle;
            for (auto v : cells.cells[k]) {
                cycle.push_back(ids[v]);
            }
            const auto site = reinterpret_cast<std::uintptr_t>(&*cells.sites[k]);
            const auto old = _colorOfSite.find(site);
            const std::uint32_t color = old != _colorOfSite.end() ? old->second : _nextColor++;
            colors.emplace(site, color);
            _sync.face(std::move(cycle), Color::fromRgba8(voronoiCellRgba(color)));
        }
        _colorOfSite = std::move(colors);
        return _sync.end();
    }

    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _sync.graph(); }
    /// The mirrored graph, for attribute changes of your own (kept for elements that survive, see
    /// GraphSync::graph).
    Graph& graph() { return _sync.graph(); }

private:
    static bool lessXy(const typename Delaunay::Geom_traits::Point_2& a,
                       const typename Delaunay::Geom_traits::Point_2& b) {
        return CGAL::compare_xy(a, b) == CGAL::SMALLER;
    }
    using KeyMap = std::map<typename Delaunay::Geom_traits::Point_2, std::uint64_t,
                            decltype(&Voronoi2Adapter::lessXy)>;

    adapters::GraphSync _sync;
    double _margin;
    std::optional<Box> _box;
    KeyMap _keys{&Voronoi2Adapter::lessXy};
    std::uint64_t _nextKey = 0;
    std::map<std::uintptr_t, std::uint32_t> _colorOfSite;
    std::uint32_t _nextColor = 0;
};

/// @}

}  // namespace nb::cgal
