// ConvexPolyhedron: the input and output of the Preparata-Hong merge, a closed convex
// polyhedron as points and faces over a CGAL kernel. `checkConvexPolyhedron` turns any
// closed polygon mesh into one with outward faces, or says why it cannot.
#pragma once

#include <CGAL/enum.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "nb/result.h"

namespace preparata_hong {

// A point of the polyhedra being merged: the left polyhedron's points come first, then
// the right one's, so one id names a point of either.
enum class PointId : std::uint32_t {};

inline std::uint32_t index(PointId id) {
    return static_cast<std::uint32_t>(id);
}

// Points and faces (cycles of indices into `points`, counter-clockwise seen from outside
// once checked). Expects, for the merge, general position across polyhedra: no four
// points of the union coplanar unless they lie on one face of one polyhedron.
template <class Kernel>
struct ConvexPolyhedron {
    using Point = typename Kernel::Point_3;
    std::vector<Point> points;
    std::vector<std::vector<std::uint32_t>> faces;
};

inline nb::Error declined(std::string reason) {
    return nb::Error{nb::ErrorCode::InvalidArgument, std::move(reason), {}, 0};
}

// The neighbours of every point along the polyhedron's edges.
template <class Kernel>
std::vector<std::vector<std::uint32_t>> neighbours(const ConvexPolyhedron<Kernel>& poly) {
    std::vector<std::set<std::uint32_t>> sets(poly.points.size());
    for (const auto& face : poly.faces) {
        for (std::size_t k = 0; k < face.size(); ++k) {
            const std::uint32_t u = face[k], v = face[(k + 1) % face.size()];
            sets[u].insert(v);
            sets[v].insert(u);
        }
    }
    std::vector<std::vector<std::uint32_t>> out;
    for (const auto& s : sets) {
        out.emplace_back(s.begin(), s.end());
    }
    return out;
}

// Checks that `poly` is a closed, strictly convex polyhedron (every face planar, every
// point not on a face strictly behind it, every edge on exactly two faces) and turns its
// faces outward. `name` names it in the reason when it is declined.
template <class Kernel>
nb::Result<void> checkConvexPolyhedron(ConvexPolyhedron<Kernel>& poly, const std::string& name) {
    using Point = typename Kernel::Point_3;
    if (poly.points.size() < 4 || poly.faces.size() < 4) {
        return declined(name + " has fewer than 4 points or faces: not a solid");
    }
    std::vector<bool> used(poly.points.size(), false);
    for (const auto& face : poly.faces) {
        if (face.size() < 3) {
            return declined(name + " has a face with fewer than 3 corners");
        }
        for (std::uint32_t v : face) {
            if (v >= poly.points.size()) {
                return declined(name + " has a face naming a missing point");
            }
            used[v] = true;
        }
    }
    for (std::size_t v = 0; v < used.size(); ++v) {
        if (!used[v]) {
            return declined(name + ": point " + std::to_string(v) + " is on no face");
        }
    }
    // The centroid of the points lies strictly inside a convex solid: faces turn away
    // from it.
    typename Kernel::FT sx = 0, sy = 0, sz = 0;
    for (const Point& p : poly.points) {
        sx += p.x();
        sy += p.y();
        sz += p.z();
    }
    const typename Kernel::FT n = static_cast<int>(poly.points.size());
    const Point centroid(sx / n, sy / n, sz / n);
    for (std::size_t f = 0; f < poly.faces.size(); ++f) {
        auto& face = poly.faces[f];
        const Point &a = poly.points[face[0]], &b = poly.points[face[1]], &c = poly.points[face[2]];
        if (CGAL::collinear(a, b, c)) {
            return declined(name + ": face " + std::to_string(f) +
                            " starts with three collinear corners");
        }
        const CGAL::Orientation side = CGAL::orientation(a, b, c, centroid);
        if (side == CGAL::COPLANAR) {
            return declined(name + " is flat");
        }
        if (side == CGAL::POSITIVE) {
            std::reverse(face.begin(), face.end());
        }
        const std::set<std::uint32_t> corners(face.begin(), face.end());
        const Point &p = poly.points[face[0]], &q = poly.points[face[1]], &r = poly.points[face[2]];
        for (std::uint32_t v = 0; v < poly.points.size(); ++v) {
            const CGAL::Orientation o = CGAL::orientation(p, q, r, poly.points[v]);
            if (corners.count(v) ? o != CGAL::COPLANAR : o != CGAL::NEGATIVE) {
                return declined(
                    name + " is not strictly convex: point " + std::to_string(v) +
                    (corners.count(v) ? " is off the plane of its face " : " is not behind face ") +
                    std::to_string(f));
            }
        }
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& face : poly.faces) {
        for (std::size_t k = 0; k < face.size(); ++k) {
            ++directed[{face[k], face[(k + 1) % face.size()]}];
        }
    }
    for (const auto& [edge, count] : directed) {
        if (count != 1 || !directed.count({edge.second, edge.first})) {
            return declined(name + " is not closed: edge " + std::to_string(edge.first) + "-" +
                            std::to_string(edge.second) + " is not on exactly two faces");
        }
    }
    return {};
}

}  // namespace preparata_hong
