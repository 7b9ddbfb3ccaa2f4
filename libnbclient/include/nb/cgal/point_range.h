/// \file
/// Ranges of CGAL points -> nb::Graph vertices. Opt-in: includes CGAL.
/// \ingroup cgal_adapters
#pragma once

#include <iterator>
#include <type_traits>

#include "nb/cgal/exact_coordinates.h"
#include "nb/cgal/half_edge_adapter.h"

namespace nb::cgal {

/// \addtogroup cgal_adapters
/// @{

/// The position of a CGAL point of either dimension (2-D points lie in the plane z = 0).
template <class Point>
adapters::VertexPosition position(const Point& p) {
    if constexpr (requires { p.z(); }) {
        return position3(p);
    } else {
        return position2(p);
    }
}

/// Mirrors a range of CGAL points (Point_2 or Point_3, any kernel) into graph vertices
/// keyed by their place in the range; exact kernels send exact coordinates.
class PointRangeAdapter {
public:
    template <class Range>
    /// Mirrors the current state; returns what could not be mirrored.
    adapters::SyncReport update(const Range& points) {
        using Point = std::remove_cvref_t<decltype(*std::begin(points))>;
        return _adapter.update(points, [](const Point& p) { return position(p); });
    }
    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _adapter.graph(); }
    /// The mirrored graph, for attribute changes of your own (kept for elements that survive, see
    /// GraphSync::graph).
    Graph& graph() { return _adapter.graph(); }

private:
    adapters::PointRangeAdapter _adapter;
};

/// The graph of `points` at once (a PointRangeAdapter used once). What could not be
/// mirrored (e.g. NaN coordinates) goes to `*report` when given.
template <class Range>
Graph pointsToGraph(const Range& points, adapters::SyncReport* report = nullptr) {
    PointRangeAdapter adapter;
    const adapters::SyncReport r = adapter.update(points);
    if (report != nullptr)
        *report = r;
    return std::move(adapter.graph());
}

/// @}

}  // namespace nb::cgal
