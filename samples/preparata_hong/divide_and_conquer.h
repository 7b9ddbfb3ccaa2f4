// divideAndConquerHull: the whole algorithm of Preparata and Hong: sort the points by x,
// split them into halves, build the hull of each half recursively and merge the two
// with HullMerge. Sets of at most 7 points (the leaves) get their hull by testing every
// triangle; each leaf and each merge is handed to the caller to show. Expects at least 4 points in
// general position with distinct x.
#pragma once

#include <CGAL/enum.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "convex_polyhedron.h"
#include "hull_merge.h"

namespace preparata_hong {

// The hull of a few points: every triangle with all other points strictly behind it.
template <class Kernel>
nb::Result<ConvexPolyhedron<Kernel>> bruteForceHull(std::vector<typename Kernel::Point_3> points) {
    ConvexPolyhedron<Kernel> hull;
    hull.points = std::move(points);
    const auto& p = hull.points;
    const auto n = static_cast<std::uint32_t>(p.size());
    std::vector<bool> used(n, false);
    for (std::uint32_t i = 0; i < n; ++i) {
        for (std::uint32_t j = i + 1; j < n; ++j) {
            for (std::uint32_t k = j + 1; k < n; ++k) {
                int above = 0, below = 0;
                for (std::uint32_t m = 0; m < n; ++m) {
                    if (m == i || m == j || m == k) {
                        continue;
                    }
                    const CGAL::Orientation o = CGAL::orientation(p[i], p[j], p[k], p[m]);
                    if (o == CGAL::COPLANAR) {
                        return declined("four points are coplanar: not in general position");
                    }
                    (o == CGAL::POSITIVE ? above : below) += 1;
                }
                if (above == 0) {
                    hull.faces.push_back({i, j, k});
                } else if (below == 0) {
                    hull.faces.push_back({i, k, j});
                } else {
                    continue;
                }
                used[i] = used[j] = used[k] = true;
            }
        }
    }
    // Points inside the hull are dropped so that every point is on a face.
    std::vector<std::uint32_t> renumber(n);
    ConvexPolyhedron<Kernel> compact;
    for (std::uint32_t v = 0; v < n; ++v) {
        if (used[v]) {
            renumber[v] = static_cast<std::uint32_t>(compact.points.size());
            compact.points.push_back(p[v]);
        }
    }
    for (auto face : hull.faces) {
        for (std::uint32_t& v : face) {
            v = renumber[v];
        }
        compact.faces.push_back(std::move(face));
    }
    return compact;
}

// The recursion; `merge` runs one HullMerge (showing it) and returns its result.
template <class Kernel>
using MergeRunner = std::function<nb::Result<ConvexPolyhedron<Kernel>>(
    const ConvexPolyhedron<Kernel>& left, const ConvexPolyhedron<Kernel>& right)>;

// Shows the hull of a leaf; an error stops the recursion.
template <class Kernel>
using LeafRunner = std::function<nb::Result<void>(const ConvexPolyhedron<Kernel>& hull)>;

template <class Kernel>
nb::Result<ConvexPolyhedron<Kernel>> divideAndConquerHull(
    std::vector<typename Kernel::Point_3> points, const MergeRunner<Kernel>& merge,
    const LeafRunner<Kernel>& leaf) {
    std::sort(points.begin(), points.end(),
              [](const auto& a, const auto& b) { return a.x() < b.x(); });
    for (std::size_t k = 1; k < points.size(); ++k) {
        if (!(points[k - 1].x() < points[k].x())) {
            return declined("two points share an x coordinate");
        }
    }
    if (points.size() < 4) {
        return declined("fewer than 4 points have no solid hull");
    }
    if (points.size() <= 7) {
        nb::Result<ConvexPolyhedron<Kernel>> hull = bruteForceHull<Kernel>(std::move(points));
        if (hull) {
            if (nb::Result<void> shown = leaf(*hull); !shown) {
                return shown.error();
            }
        }
        return hull;
    }
    const auto middle = points.begin() + static_cast<std::ptrdiff_t>(points.size() / 2);
    nb::Result<ConvexPolyhedron<Kernel>> left =
        divideAndConquerHull<Kernel>({points.begin(), middle}, merge, leaf);
    if (!left) {
        return left;
    }
    nb::Result<ConvexPolyhedron<Kernel>> right =
        divideAndConquerHull<Kernel>({middle, points.end()}, merge, leaf);
    if (!right) {
        return right;
    }
    return merge(*left, *right);
}

}  // namespace preparata_hong
