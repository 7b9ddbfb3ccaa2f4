/// \file
/// LEDA lists of d3_rat_point -> nb::Graph vertices. Opt-in: includes LEDA (commercial;
/// built only when LEDA is found). A thin layer over nb::adapters::PointRangeAdapter.
/// \ingroup leda_adapters
#pragma once

#include <LEDA/core/list.h>

#include <vector>

#include "nb/cgal/half_edge_adapter.h"
#include "nb/leda/rat_point.h"

namespace nb::leda {

/// \addtogroup leda_adapters
/// @{

/// Mirrors a leda::list<d3_rat_point> into graph vertices keyed by list position.
class PointListAdapter {
public:
    /// Mirrors the current state; returns what could not be mirrored.
    adapters::SyncReport update(const ::leda::list<::leda::d3_rat_point>& points) {
        std::vector<::leda::d3_rat_point> copy;
        ::leda::d3_rat_point p;
        forall(p, points) {
            copy.push_back(p);
        }
        return _adapter.update(copy, [](const ::leda::d3_rat_point& q) { return position(q); });
    }
    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _adapter.graph(); }
    /// The mirrored graph, for attribute changes of your own (kept for elements that survive, see
    /// GraphSync::graph).
    Graph& graph() { return _adapter.graph(); }

private:
    adapters::PointRangeAdapter _adapter;
};

/// @}

}  // namespace nb::leda
