// LEDA lists of d3_rat_point -> nb::Graph vertices. Opt-in: includes LEDA (commercial;
// built only when LEDA is found). A thin layer over nb::adapters::PointRangeAdapter.
#pragma once

#include <LEDA/core/list.h>

#include <vector>

#include "nb/cgal/half_edge_adapter.h"
#include "nb/leda/rat_point.h"

namespace nb::leda {

/// Mirrors a leda::list<d3_rat_point> into graph vertices keyed by list position.
class PointListAdapter {
public:
    adapters::SyncReport update(const ::leda::list<::leda::d3_rat_point>& points) {
        std::vector<::leda::d3_rat_point> copy;
        ::leda::d3_rat_point p;
        forall(p, points) {
            copy.push_back(p);
        }
        return _adapter.update(copy, [](const ::leda::d3_rat_point& q) { return position(q); });
    }
    const Graph& graph() const { return _adapter.graph(); }
    Graph& graph() { return _adapter.graph(); }

private:
    adapters::PointRangeAdapter _adapter;
};

}  // namespace nb::leda
