// Built only when LEDA is installed (see libnbclient/include/nb/leda/README.md).
#include <LEDA/geo/d3_rat_point.h>
#include <LEDA/graph/graph.h>
#include <gtest/gtest.h>

#include "nb/leda/graph.h"
#include "nb/leda/point_list.h"

namespace nb {
namespace {

TEST(LedaAdapters, TriangleMapWithExactCoordinates) {
    ::leda::GRAPH<::leda::d3_rat_point, int> g;
    const auto a = g.new_node(::leda::d3_rat_point(0, 0, 0, 1));
    const auto b = g.new_node(::leda::d3_rat_point(1, 0, 0, 3));
    const auto c = g.new_node(::leda::d3_rat_point(0, 1, 0, 1));
    const auto ab = g.new_edge(a, b), ba = g.new_edge(b, a);
    const auto bc = g.new_edge(b, c), cb = g.new_edge(c, b);
    const auto ca = g.new_edge(c, a), ac = g.new_edge(a, c);
    g.set_reversal(ab, ba);
    g.set_reversal(bc, cb);
    g.set_reversal(ca, ac);
    g.make_map();
    const Graph graph = leda::toGraph(g);
    EXPECT_EQ(graph.vertexCount(), 3u);
    EXPECT_EQ(graph.edgeCount(), 3u);
    EXPECT_EQ(graph.faceCount(), 2u);
    EXPECT_EQ(graph.exactPosition(VertexId(1))->x.text(), "1/3");
}

TEST(LedaAdapters, PointList) {
    ::leda::list<::leda::d3_rat_point> points;
    points.append(::leda::d3_rat_point(1, 2, 3, 7));
    leda::PointListAdapter adapter;
    adapter.update(points);
    EXPECT_EQ(adapter.graph().exactPosition(VertexId(0))->z.text(), "3/7");
}

}  // namespace
}  // namespace nb
