// compareWithConvexHull3: checks a merged hull against CGAL::convex_hull_3 of the same
// points, exactly. The two agree when they have the same vertices and the same facets:
// CGAL triangulates coplanar facets, so its triangles are grouped by plane first, and
// every face of the merged hull must be a closed, outward, supporting facet.
#pragma once

#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "convex_polyhedron.h"

namespace preparata_hong {

template <class Kernel>
nb::Result<void> compareWithConvexHull3(const ConvexPolyhedron<Kernel>& hull,
                                        const std::vector<typename Kernel::Point_3>& points) {
    using Point = typename Kernel::Point_3;
    using Polyhedron = CGAL::Polyhedron_3<Kernel>;
    auto mismatch = [](const std::string& what) {
        return nb::Error{
            nb::ErrorCode::Internal, "differs from CGAL's convex_hull_3: " + what, {}, 0};
    };
    Polyhedron reference;
    CGAL::convex_hull_3(points.begin(), points.end(), reference);

    const std::set<Point> mine(hull.points.begin(), hull.points.end());
    std::set<Point> theirs;
    for (auto v = reference.vertices_begin(); v != reference.vertices_end(); ++v) {
        theirs.insert(v->point());
    }
    if (mine != theirs || mine.size() != hull.points.size()) {
        return mismatch(std::to_string(hull.points.size()) + " vertices where it has " +
                        std::to_string(theirs.size()) + " (or other ones)");
    }
    // The facets of CGAL's hull, one per distinct plane.
    std::vector<typename Kernel::Plane_3> planes;
    for (auto f = reference.facets_begin(); f != reference.facets_end(); ++f) {
        auto h = f->halfedge();
        const typename Kernel::Plane_3 plane(h->vertex()->point(), h->next()->vertex()->point(),
                                             h->next()->next()->vertex()->point());
        bool known = false;
        for (const auto& other : planes) {
            known = known || other == plane;
        }
        if (!known) {
            planes.push_back(plane);
        }
    }
    if (planes.size() != hull.faces.size()) {
        return mismatch(std::to_string(hull.faces.size()) + " faces where it has " +
                        std::to_string(planes.size()) + " facets");
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& face : hull.faces) {
        const typename Kernel::Plane_3 plane(hull.points[face[0]], hull.points[face[1]],
                                             hull.points[face[2]]);
        bool found = false;
        for (const auto& other : planes) {
            found = found || other == plane;
        }
        if (!found) {
            return mismatch("a face lies in no facet's plane (or faces inward)");
        }
        for (std::size_t k = 0; k < face.size(); ++k) {
            if (!plane.has_on(hull.points[face[k]])) {
                return mismatch("a face is not planar");
            }
            ++directed[{face[k], face[(k + 1) % face.size()]}];
        }
    }
    for (const auto& [edge, count] : directed) {
        if (count != 1 || !directed.count({edge.second, edge.first})) {
            return mismatch("the faces do not close up: edge " + std::to_string(edge.first) + "-" +
                            std::to_string(edge.second));
        }
    }
    return {};
}

}  // namespace preparata_hong
