// The operators' computation paths and the PolyMesh <-> nb::Graph conversions.
#include "nb/ops/operator_paths.h"

#include <gtest/gtest.h>

#include "nb/ops/graph_conversion.h"
#include "nb/ops/platonic_solids.h"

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
    const auto capped = randomPointsOutput({PointDomain::Box, -3, 1.0, 1});
    EXPECT_EQ(capped.graph.vertexCount(), 0u);
    EXPECT_FALSE(capped.message.empty());
    const auto vd = voronoiOutput({}, Kernel::Exact, 0.25);
    EXPECT_EQ(vd.graph.faceCount(), 0u);
}

}  // namespace
}  // namespace nb::ops
