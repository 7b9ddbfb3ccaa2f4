// LawsonFlips: Lawson's flip algorithm, which turns any triangulation of a point set
// into its Delaunay triangulation by flipping illegal edges. An edge between two
// triangles is illegal when the far corner of one lies inside the circumcircle of the
// other; lifted onto the paraboloid z = x^2 + y^2 that is the edge being a reflex edge
// of the lifted surface, and flipping it replaces the upper two faces of the tetrahedron
// of the four lifted points by its lower two. Every test is CGAL's exact in-circle
// predicate on the triangulation's kernel.
//
// Generic over a CGAL 2-D triangulation whose vertices carry their point's index as
// info (Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>).
#pragma once

#include <CGAL/enum.h>

#include <array>
#include <cstdint>
#include <optional>

namespace lawson_flips {

template <class Triangulation>
class LawsonFlips {
public:
    using FaceHandle = typename Triangulation::Face_handle;

    // An illegal edge a-b of triangles (a, b, c) and (b, a, d), counter-clockwise; the
    // flip replaces it by c-d. Point indices are the vertices' info.
    struct IllegalEdge {
        FaceHandle face;
        int opposite = 0;  // index in `face` of c
        std::uint32_t a = 0, b = 0, c = 0, d = 0;
    };

    // Expects `triangulation` to outlive this object.
    explicit LawsonFlips(Triangulation& triangulation) : _triangulation(triangulation) {}

    // The first illegal edge in the triangulation's edge order, or nothing once the
    // triangulation is Delaunay.
    std::optional<IllegalEdge> nextIllegalEdge() const {
        for (auto e = _triangulation.finite_edges_begin(); e != _triangulation.finite_edges_end();
             ++e) {
            const FaceHandle f = e->first;
            const int i = e->second;
            const FaceHandle g = f->neighbor(i);
            if (_triangulation.is_infinite(f) || _triangulation.is_infinite(g)) {
                continue;  // a hull edge is always legal
            }
            const auto d = _triangulation.mirror_vertex(f, i);
            if (CGAL::side_of_oriented_circle(f->vertex(0)->point(), f->vertex(1)->point(),
                                              f->vertex(2)->point(),
                                              d->point()) == CGAL::ON_POSITIVE_SIDE) {
                return IllegalEdge{f,
                                   i,
                                   f->vertex(Triangulation::ccw(i))->info(),
                                   f->vertex(Triangulation::cw(i))->info(),
                                   f->vertex(i)->info(),
                                   d->info()};
            }
        }
        return std::nullopt;
    }

    // Flips an edge nextIllegalEdge() just returned (an illegal edge's quadrilateral is
    // convex, so the flip is always possible).
    void flip(const IllegalEdge& edge) {
        _triangulation.flip(edge.face, edge.opposite);
        ++_flips;
    }

    std::size_t flips() const { return _flips; }

private:
    Triangulation& _triangulation;
    std::size_t _flips = 0;
};

}  // namespace lawson_flips
