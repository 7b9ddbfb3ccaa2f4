// Merge Vertices and Join on tiny and degenerate graphs: the thesis's wedge from a cube,
// faces that collapse or split, point clouds, colours, exact coordinates.
#include "nb/ops/graph_editing.h"

#include <gtest/gtest.h>

#include <map>

#include "nb/error.h"
#include "nb/ops/graph_conversion.h"
#include "nb/ops/platonic_solids.h"

namespace nb::ops {
namespace {

Graph cube() {
    return toGraph(*platonicSolid(PlatonicSolid::Cube, "1/3"));
}

// Every directed edge of the face cycles is used exactly once, and its reverse too: a
// closed surface with consistent orientation.
bool isClosedSurface(const Graph& g) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (FaceId f : g.faces()) {
        const auto cycle = g.faceVertices(f);
        for (std::size_t i = 0; i < cycle.size(); ++i) {
            ++uses[{cycle[i].value(), cycle[(i + 1) % cycle.size()].value()}];
        }
    }
    for (const auto& [edge, n] : uses) {
        if (n != 1 || uses.count({edge.second, edge.first}) == 0) {
            return false;
        }
    }
    return uses.size() == 2 * g.edgeCount();
}

TEST(MergeVertices, TwoMergesTurnACubeIntoTheThesisWedge) {
    Graph g = cube();
    // Face a b c d: merging (a, d) and then (b, c) replaces it by the single edge a-b.
    const FaceId front = g.faces().front();
    const auto face = g.faceVertices(front);
    const VertexId a = face[0], b = face[1], c = face[2], d = face[3];
    const auto aExact = g.exactPosition(a);
    ASSERT_TRUE(aExact);

    MergeOutcome first = mergeVertices(g, a, d);
    EXPECT_EQ(g.vertexCount(), 7u);
    EXPECT_EQ(g.edgeCount(), 11u);  // d's edges to its two other neighbours move to a
    EXPECT_EQ(g.faceCount(), 6u);
    EXPECT_EQ(first.edgesAdded, 2u);  // to c and to d's neighbour behind
    EXPECT_EQ(first.facesKept, 3u);
    EXPECT_EQ(first.facesCollapsed, 0u);
    EXPECT_TRUE(isClosedSurface(g));
    EXPECT_FALSE(g.contains(d));
    EXPECT_EQ(g.exactPosition(a), aExact);  // the first vertex keeps its exact position

    MergeOutcome second = mergeVertices(g, b, c);
    EXPECT_EQ(second.facesCollapsed, 1u);  // the front triangle a b c is now the edge a-b
    EXPECT_EQ(second.facesDropped, 0u);
    EXPECT_EQ(g.vertexCount(), 6u);
    EXPECT_EQ(g.edgeCount(), 9u);
    EXPECT_EQ(g.faceCount(), 5u);
    EXPECT_TRUE(isClosedSurface(g));
    std::map<std::size_t, int> sizes;
    for (FaceId f : g.faces()) {
        ++sizes[g.faceVertices(f).size()];
    }
    EXPECT_EQ(sizes, (std::map<std::size_t, int>{{3, 2}, {4, 3}}));
    EXPECT_TRUE(g.findEdge(a, b));
}

TEST(MergeVertices, ATriangleCollapsesToAnEdge) {
    Graph g;
    const VertexId v0 = g.addVertex(nb::Vec3{0, 0, 0});
    const VertexId v1 = g.addVertex(nb::Vec3{1, 0, 0});
    const VertexId v2 = g.addVertex(nb::Vec3{0, 1, 0});
    g.addFace({v0, v1, v2});
    const MergeOutcome out = mergeVertices(g, v0, v1);
    EXPECT_EQ(out.facesCollapsed, 1u);
    EXPECT_EQ(g.vertexCount(), 2u);
    EXPECT_EQ(g.edgeCount(), 1u);
    EXPECT_EQ(g.faceCount(), 0u);
    EXPECT_TRUE(g.findEdge(v0, v2));
    EXPECT_EQ(g.position(v0), (nb::Vec3{0, 0, 0}));
}

TEST(MergeVertices, OppositeCornersOfASquareSplitItIntoEdges) {
    Graph g;
    std::vector<VertexId> v;
    for (int i = 0; i < 4; ++i) {
        v.push_back(g.addVertex(nb::Vec3{double(i % 2), double(i / 2), 0}));
    }
    g.addFace({v[0], v[1], v[3], v[2]});
    // 0 and 3 are not adjacent: the cycle 0 1 0 2 splits into two 2-cycles.
    const MergeOutcome out = mergeVertices(g, v[0], v[3]);
    EXPECT_EQ(out.facesCollapsed, 2u);
    EXPECT_EQ(out.edgesAdded, 0u);  // 3's neighbours 1 and 2 are 0's already
    EXPECT_EQ(g.faceCount(), 0u);
    EXPECT_EQ(g.edgeCount(), 2u);
    EXPECT_EQ(g.vertexCount(), 3u);
}

TEST(MergeVertices, PointsAndFreeEdgesKeepTheirColours) {
    Graph g;
    const VertexId u = g.addVertex(nb::Vec3{0, 0, 0});
    const VertexId v = g.addVertex(nb::Vec3{1, 0, 0});
    const VertexId w = g.addVertex(nb::Vec3{2, 0, 0});
    const VertexId lone = g.addVertex(nb::Vec3{5, 5, 5});
    const EdgeId vw = g.addEdge(v, w);
    g.setColor(vw, Color::fromRgba8(0xff0000ffu));
    g.setColor(u, Color::fromRgba8(0x00ff00ffu));
    const MergeOutcome out = mergeVertices(g, u, v);
    EXPECT_EQ(out.edgesAdded, 1u);
    const auto uw = g.findEdge(u, w);
    ASSERT_TRUE(uw);
    EXPECT_EQ(g.color(*uw)->toRgba8(), 0xff0000ffu);
    EXPECT_EQ(g.color(u)->toRgba8(), 0x00ff00ffu);
    EXPECT_TRUE(g.contains(lone));
    EXPECT_EQ(g.vertexCount(), 3u);
    // A lone point takes over w's edge to u.
    mergeVertices(g, lone, w);
    EXPECT_EQ(g.vertexCount(), 2u);
    EXPECT_EQ(g.edgeCount(), 1u);
    EXPECT_TRUE(g.findEdge(lone, u));
    EXPECT_EQ(g.position(lone), (nb::Vec3{5, 5, 5}));
}

TEST(MergeVertices, ExpectsTwoDistinctVerticesOfTheGraph) {
    Graph g = cube();
    EXPECT_THROW(mergeVertices(g, VertexId(0), VertexId(0)), Exception);
    EXPECT_THROW(mergeVertices(g, VertexId(0), VertexId(99)), Exception);
    EXPECT_EQ(g.vertexCount(), 8u);
}

TEST(JoinedGraph, WorldCoordinatesExactWherePresentColoursKept) {
    const Graph exactCube = cube();
    Graph points;
    const VertexId p = points.addVertex(nb::Vec3{0.1, 0.2, 0.3});
    const VertexId q = points.addVertex(nb::Vec3{1, 1, 1});
    points.addEdge(p, q);
    points.setColor(q, Color::fromRgba8(0x11223344u));
    MeshProperties moved;
    moved.worldPosition = nb::Vec3{1, 0, 0};
    moved.worldScale = nb::Vec3{2, 2, 2};
    moved.defaultFaceColor = Color::fromRgba8(0x0000ffffu);
    MeshProperties plain;
    plain.defaultVertexColor = Color::fromRgba8(0xffffffffu);

    const Graph joined = joinedGraph({{&exactCube, moved, {}}, {&points, plain, {}}});
    EXPECT_EQ(joined.vertexCount(), 10u);
    EXPECT_EQ(joined.edgeCount(), 13u);
    EXPECT_EQ(joined.faceCount(), 6u);
    // Cube vertex (±1/3, ...) scaled by 2 and moved by x + 1: exact text, no rounding.
    for (VertexId v : exactCube.vertices()) {
        const auto in = *exactCube.exactPosition(v);
        const auto out = joined.exactPosition(v);  // the first mesh keeps its ids
        ASSERT_TRUE(out);
        EXPECT_EQ(out->x.text(), in.x.sign() > 0 ? "5/3" : "1/3");
        EXPECT_EQ(out->y.text(), in.y.sign() > 0 ? "2/3" : "-2/3");
    }
    for (FaceId f : joined.faces()) {
        EXPECT_EQ(joined.color(f)->toRgba8(), 0x0000ffffu);  // the mesh default, made explicit
    }
    // The points stay double-only and keep their colours.
    const VertexId p2(8), q2(9);
    EXPECT_FALSE(joined.hasExactPosition(p2));
    EXPECT_EQ(joined.position(p2), (nb::Vec3{0.1, 0.2, 0.3}));
    EXPECT_EQ(joined.color(q2)->toRgba8(), 0x11223344u);
    EXPECT_EQ(joined.color(p2)->toRgba8(), 0xffffffffu);
    EXPECT_TRUE(joined.findEdge(p2, q2));
}

TEST(JoinedGraph, NothingToJoinIsAnEmptyGraph) {
    const Graph empty;
    EXPECT_EQ(joinedGraph({{&empty, {}, {}}}).vertexCount(), 0u);
    EXPECT_EQ(joinedGraph({}).vertexCount(), 0u);
}

}  // namespace
}  // namespace nb::ops
