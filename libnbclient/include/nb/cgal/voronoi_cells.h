/// \file
/// Bounded 2-D Voronoi cells from a CGAL Delaunay triangulation. Opt-in: includes CGAL.
/// Pure geometry (no Nubuck types): shared by the Voronoi adapter and the built-in
/// Voronoi operator.
/// \ingroup cgal_adapters
#pragma once

#include <CGAL/Iso_rectangle_2.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <type_traits>
#include <utility>
#include <vector>

namespace nb::cgal {

/// \addtogroup cgal_adapters
/// @{

/// The Voronoi diagram of a Delaunay triangulation's vertices, clipped to a rectangle.
/// `vertices` are shared between cells; `cells[k]` is the counter-clockwise cycle of
/// vertex indices of the cell of site `sites[k]` (one cell per finite vertex, in the
/// triangulation's vertex order).
template <class Delaunay>
struct VoronoiCells {
    /// The kernel's 2-D point.
    using Point = typename Delaunay::Geom_traits::Point_2;
    /// The Voronoi vertices, shared between cells.
    std::vector<Point> vertices;
    /// Per site, the counter-clockwise cycle of indices into `vertices`.
    std::vector<std::vector<std::uint32_t>> cells;
    /// The sites, in the triangulation's vertex order.
    std::vector<typename Delaunay::Vertex_handle> sites;
};

/// A distinguishable colour (0xRRGGBBAA) for cell number k: hues a golden angle apart.
inline std::uint32_t voronoiCellRgba(std::uint32_t k) {
    const double hue = std::fmod(static_cast<double>(k) * 0.618033988749895, 1.0) * 6.0;
    const double s = 0.45, v = 0.95, c = v * s;
    const double x = c * (1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0));
    double r = 0, g = 0, b = 0;
    switch (static_cast<int>(hue)) {
        case 0:
            r = c, g = x;
            break;
        case 1:
            r = x, g = c;
            break;
        case 2:
            g = c, b = x;
            break;
        case 3:
            g = x, b = c;
            break;
        case 4:
            r = x, b = c;
            break;
        default:
            r = c, b = x;
            break;
    }
    auto byte = [&](double u) {
        return static_cast<std::uint32_t>(std::lround((u + v - c) * 255.0));
    };
    return (byte(r) << 24) | (byte(g) << 16) | (byte(b) << 8) | 0xffu;
}

/// The bounding box of the sites enlarged by `marginFraction` of its larger side (by 1
/// when all sites coincide), so every site lies strictly inside its clipped cell.
/// Expects at least one finite vertex.
template <class Delaunay>
CGAL::Iso_rectangle_2<typename Delaunay::Geom_traits> voronoiBox(const Delaunay& dt,
                                                                 double marginFraction) {
    using FT = typename Delaunay::Geom_traits::FT;
    auto v = dt.finite_vertices_begin();
    FT minX = v->point().x(), maxX = minX, minY = v->point().y(), maxY = minY;
    for (; v != dt.finite_vertices_end(); ++v) {
        minX = CGAL::min(minX, v->point().x());
        maxX = CGAL::max(maxX, v->point().x());
        minY = CGAL::min(minY, v->point().y());
        maxY = CGAL::max(maxY, v->point().y());
    }
    const FT extent = CGAL::max(maxX - minX, maxY - minY);
    const FT margin = extent > 0 ? extent * FT(marginFraction) : FT(1);
    return {typename Delaunay::Geom_traits::Point_2(minX - margin, minY - margin),
            typename Delaunay::Geom_traits::Point_2(maxX + margin, maxY + margin)};
}

/// Computes the cells by clipping the box with the bisector half-planes of each site's
/// Delaunay neighbours (exact with an exact-construction kernel). Cells share vertices:
/// with exact constructions by exact equality, otherwise within 1e-9 of the box size
/// (rounded clip points of two cells differ in the last bits).
template <class Delaunay>
VoronoiCells<Delaunay> voronoiCells(
    const Delaunay& dt, const CGAL::Iso_rectangle_2<typename Delaunay::Geom_traits>& box) {
    using K = typename Delaunay::Geom_traits;
    using FT = typename K::FT;
    using P = typename K::Point_2;
    constexpr bool kExact = !std::is_floating_point_v<FT>;
    VoronoiCells<Delaunay> out;

    std::map<const void*, std::vector<typename Delaunay::Vertex_handle>> neighbours;
    if (dt.dimension() >= 1) {
        for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
            const auto a = e->first->vertex(e->first->cw(e->second));
            const auto b = e->first->vertex(e->first->ccw(e->second));
            neighbours[&*a].push_back(b);
            neighbours[&*b].push_back(a);
        }
    }

    auto less = [](const P& a, const P& b) { return CGAL::compare_xy(a, b) == CGAL::SMALLER; };
    std::map<P, std::uint32_t, decltype(less)> exactIds(less);
    const double tolerance = std::max(CGAL::to_double(box.xmax() - box.xmin()),
                                      CGAL::to_double(box.ymax() - box.ymin())) *
                             1e-9;
    std::map<std::pair<long long, long long>, std::vector<std::uint32_t>> grid;
    auto vertexId = [&](const P& p) -> std::uint32_t {
        if constexpr (kExact) {
            const auto [it, inserted] =
                exactIds.emplace(p, static_cast<std::uint32_t>(out.vertices.size()));
            if (inserted) {
                out.vertices.push_back(p);
            }
            return it->second;
        } else {
            const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
            const long long gx = std::llround(x / tolerance), gy = std::llround(y / tolerance);
            for (long long dx = -1; dx <= 1; ++dx) {
                for (long long dy = -1; dy <= 1; ++dy) {
                    const auto cell = grid.find({gx + dx, gy + dy});
                    if (cell == grid.end()) {
                        continue;
                    }
                    for (std::uint32_t id : cell->second) {
                        const P& q = out.vertices[id];
                        if (std::fabs(CGAL::to_double(q.x()) - x) <= tolerance &&
                            std::fabs(CGAL::to_double(q.y()) - y) <= tolerance) {
                            return id;
                        }
                    }
                }
            }
            const auto id = static_cast<std::uint32_t>(out.vertices.size());
            out.vertices.push_back(p);
            grid[{gx, gy}].push_back(id);
            return id;
        }
    };

    for (auto s = dt.finite_vertices_begin(); s != dt.finite_vertices_end(); ++s) {
        const P& site = s->point();
        std::vector<P> cell = {P(box.xmin(), box.ymin()), P(box.xmax(), box.ymin()),
                               P(box.xmax(), box.ymax()), P(box.xmin(), box.ymax())};
        for (const auto& t : neighbours[&*s]) {
            // Keep the half-plane nearer to the site: d.p <= d.m, d = t - s, m the midpoint.
            const auto d = t->point() - site;
            const FT bound = d * (CGAL::midpoint(site, t->point()) - CGAL::ORIGIN);
            std::vector<P> clipped;
            for (std::size_t k = 0; k < cell.size(); ++k) {
                const P& a = cell[k];
                const P& b = cell[(k + 1) % cell.size()];
                const FT fa = d * (a - CGAL::ORIGIN) - bound;
                const FT fb = d * (b - CGAL::ORIGIN) - bound;
                if (fa <= 0) {
                    clipped.push_back(a);
                }
                if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
                    clipped.push_back(a + (b - a) * (fa / (fa - fb)));
                }
            }
            cell = std::move(clipped);
        }
        std::vector<std::uint32_t> cycle;
        for (const P& p : cell) {
            const auto id = vertexId(p);
            if (cycle.empty() || cycle.back() != id) {
                cycle.push_back(id);
            }
        }
        while (cycle.size() > 1 && cycle.front() == cycle.back()) {
            cycle.pop_back();
        }
        if (cycle.size() >= 3) {
            out.cells.push_back(std::move(cycle));
            out.sites.push_back(s);
        }
    }
    return out;
}

/// @}

}  // namespace nb::cgal
