// The operators' computation paths and the PolyMesh <-> nb::Graph conversions.
#include "nb/ops/operator_paths.h"

#include <gtest/gtest.h>

#include "nb/ops/graph_conversion.h"
#include "nb/ops/platonic_solids.h"
#include "nb/testing.h"

namespace nb::ops {
namespace {

TEST(GraphConversion, RoundTripKeepsExactTextFacesEdgesAndColours) {
    auto mesh = *platonicSolid(PlatonicSolid::Icosahedron, "5/3");
    mesh.faceColors.assign(mesh.faces.size(), 0x336699ffu);
    mesh.addVertex({9, 9, 9}, ops::ExactPoint3{"9", "9", "9"});
    mesh.edges.push_back({0, 12});
    const Graph g = toGraph(mesh);
    EXPECT_EQ(g.vertexCount(), 13u);
    EXPECT_EQ(g.faceCount(), 20u);
    EXPECT_EQ(g.edgeCount(), 31u);
    EXPECT_EQ(g.color(FaceId(3))->toRgba8(), 0x336699ffu);
    const PolyMesh back = toPolyMesh(g);
    EXPECT_EQ(back.exact, mesh.exact);
    EXPECT_EQ(back.faces, mesh.faces);
    EXPECT_EQ(back.edges, mesh.edges);
    EXPECT_EQ(back.faceColors, mesh.faceColors);
}

PolyMesh randomCloud(PointDomain domain, std::int64_t count, std::uint64_t seed) {
    return randomPoints({domain, count, 1.0, seed}).mesh;
}

TEST(GraphConversion, PointGraphSendsOnlyWhatChanged) {
    PointGraph points;
    testing::MeshUpdateEncoder encoder;
    points.assign(randomCloud(PointDomain::Box, 1000, 1));
    ASSERT_GT(encoder.updateBytes(points.graph()).value(), 1000u * 24);
    const std::vector<VertexId> first = points.graph().vertices();
    // The same points again: nothing to send.
    points.assign(randomCloud(PointDomain::Box, 1000, 1));
    EXPECT_EQ(encoder.updateBytes(points.graph()).value(), 0u);
    // Twice as many: the first thousand keep their ids and positions, only the new ones go.
    const PolyMesh more = randomCloud(PointDomain::Box, 2000, 1);
    points.assign(more);
    const std::size_t grown = encoder.updateBytes(points.graph()).value();
    EXPECT_GT(grown, 1000u * 24);
    EXPECT_LT(grown, 1000u * 24 * 12 / 10);
    ASSERT_EQ(points.graph().vertexCount(), 2000u);
    for (std::size_t i = 0; i < first.size(); ++i) {
        const nb::Vec3 p = points.graph().position(first[i]);
        EXPECT_EQ(p, (nb::Vec3{more.positions[i].x, more.positions[i].y, more.positions[i].z}));
    }
    // Back to a thousand: removals only, far smaller than the points.
    points.assign(randomCloud(PointDomain::Box, 1000, 1));
    EXPECT_EQ(points.graph().vertices(), first);
    EXPECT_LT(encoder.updateBytes(points.graph()).value(), 1000u * 8);
    // Up again: the same ids as the first time, so they stay dense.
    const std::vector<VertexId> grownIds = [&] {
        points.assign(more);
        return points.graph().vertices();
    }();
    EXPECT_EQ(grownIds.back(), VertexId(1999));
    EXPECT_EQ(points.graph().vertexIdBound(), 2000u);
    EXPECT_LT(encoder.updateBytes(points.graph()).value(), 1000u * 24 * 12 / 10);
    points.assign(randomCloud(PointDomain::Box, 1000, 1));
    encoder.updateBytes(points.graph()).value();
    // Another seed moves every point, under the same ids.
    const PolyMesh moved = randomCloud(PointDomain::Box, 1000, 2);
    points.assign(moved);
    EXPECT_EQ(points.graph().vertices(), first);
    EXPECT_EQ(points.graph().position(first[7]),
              (nb::Vec3{moved.positions[7].x, moved.positions[7].y, moved.positions[7].z}));
    EXPECT_GT(encoder.updateBytes(points.graph()).value(), 1000u * 24);
}

TEST(GraphConversion, PointGraphKeepsExactCoordinatesAndColours) {
    PointGraph points;
    const PolyMesh lifted = randomCloud(PointDomain::Paraboloid, 50, 4);
    ASSERT_TRUE(lifted.hasExact());
    points.assign(lifted);
    const VertexId v = points.graph().vertices()[9];
    EXPECT_EQ(points.graph().exactPosition(v)->z.text(), lifted.exact[9].z);
    // Doubles replace the exact coordinates.
    PolyMesh flat = randomCloud(PointDomain::Disc, 50, 4);
    points.assign(flat);
    EXPECT_FALSE(points.graph().hasExactPosition(v));
    // Colours are set, and a vertex that loses its colour loses it in the graph too.
    flat.vertexColors.assign(50, 0x336699ffu);
    points.assign(flat);
    EXPECT_EQ(points.graph().color(v)->toRgba8(), 0x336699ffu);
    flat.vertexColors.clear();
    testing::MeshUpdateEncoder encoder;
    points.assign(flat);
    ASSERT_TRUE(encoder.update(points.graph()));
    ASSERT_EQ(points.graph().vertexCount(), 50u);
    EXPECT_EQ(points.graph().vertexIdBound(), 50u);
    for (VertexId w : points.graph().vertices()) {
        EXPECT_FALSE(points.graph().color(w).has_value());
    }
    points.clear();
    EXPECT_EQ(points.graph().vertexCount(), 0u);
}

TEST(GraphConversion, WorldPointsApplyTheTransformExactly) {
    Graph g;
    g.addVertex(nb::ExactPoint3{Rational(1, 3), Rational(0), Rational(-1)});
    g.addVertex(nb::Vec3{0.5, 0.25, 0.0});  // no exact value: its double is exact
    MeshProperties props;
    props.worldPosition = nb::Vec3{1.0, 0.0, 0.5};
    props.worldScale = nb::Vec3{2.0, 1.0, 1.0};
    const PointSet points = worldPoints({{&g, props, {}}});
    ASSERT_EQ(points.size(), 2u);
    EXPECT_EQ(points.exact[0].x, "5/3");  // 1/3 * 2 + 1
    EXPECT_EQ(points.exact[0].z, "-1/2");
    EXPECT_EQ(points.exact[1].x, "2");
    EXPECT_EQ(points.exact[1].y, "1/4");
    // Only selected vertices when given.
    EXPECT_EQ(worldPoints({{&g, {}, {VertexId(1)}}}).size(), 1u);
}

TEST(OperatorPaths, HullPathMatchesTheBareHull) {
    const Graph points = randomPointsOperatorPath(2000, 3, PointDomain::Ball);
    EXPECT_EQ(points.vertexCount(), 2000u);
    const Graph hull = hullOperatorPath(points);
    EXPECT_EQ(hull.vertexCount(), bareCgalHull(worldPoints({{&points, {}, {}}})));
    EXPECT_EQ(static_cast<long>(hull.vertexCount()) - static_cast<long>(hull.edgeCount()) +
                  static_cast<long>(hull.faceCount()),
              2);
    // The input's doubles are exact, so the hull's vertices (input points) need no text ...
    for (VertexId v : hull.vertices()) {
        ASSERT_FALSE(hull.hasExactPosition(v));
    }
    // ... while exact input (paraboloid heights) keeps its exact text.
    const Graph lifted =
        hullOperatorPath(randomPointsOperatorPath(300, 3, PointDomain::Paraboloid));
    EXPECT_GT(lifted.vertexCount(), 3u);
    for (VertexId v : lifted.vertices()) {
        ASSERT_TRUE(lifted.hasExactPosition(v));
    }
}

TEST(OperatorPaths, DegenerateInputsGiveMessagesNotErrors) {
    const auto empty = convexHullOutput({}, Kernel::Exact);
    EXPECT_EQ(empty.graph.vertexCount(), 0u);
    EXPECT_FALSE(empty.message.empty());
    const auto bad = platonicSolidOutput(PlatonicSolid::Cube, "-2");
    EXPECT_EQ(bad.graph.vertexCount(), 0u);
    EXPECT_NE(bad.message.find("not a positive"), std::string::npos);
    PointGraph none;
    const auto capped = randomPointsInto({PointDomain::Box, -3, 1.0, 1}, none);
    EXPECT_EQ(none.graph().vertexCount(), 0u);
    EXPECT_FALSE(capped.message.empty());
    const auto vd = voronoiOutput({}, Kernel::Exact, 0.25);
    EXPECT_EQ(vd.graph.faceCount(), 0u);
}

}  // namespace
}  // namespace nb::ops
