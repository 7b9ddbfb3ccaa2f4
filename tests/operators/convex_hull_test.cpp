#include <gtest/gtest.h>

#include "mesh_checks.h"
#include "nb/ops/algorithms.h"
#include "nb/ops/random_points.h"
#include "nb/ops/rational_text.h"

namespace nb::ops {
namespace {

PointSet exactPoints(const std::vector<std::array<const char*, 3>>& coords) {
    PointSet ps;
    for (const auto& c : coords) {
        ExactPoint3 e{*rational::canonical(c[0]), *rational::canonical(c[1]),
                      *rational::canonical(c[2])};
        ps.positions.push_back(rational::doublesFromExact(e));
        ps.exact.push_back(e);
    }
    return ps;
}

std::vector<test::Q3> allExact(const PointSet& ps) {
    std::vector<test::Q3> out;
    for (std::uint32_t i = 0; i < ps.size(); ++i) {
        out.push_back(test::exactOf(ps, i));
    }
    return out;
}

class ConvexHull : public ::testing::TestWithParam<Kernel> {};

void expectConvexHullOf(const HullResult& hull, const PointSet& input) {
    ASSERT_EQ(hull.dimension, 3);
    EXPECT_EQ(hull.mesh.validate(), "");
    EXPECT_TRUE(test::isClosedAndOriented(hull.mesh));
    EXPECT_EQ(test::eulerCharacteristic(hull.mesh), 2);
    EXPECT_TRUE(test::isConvexPolyhedron(hull.mesh, allExact(input)));
    ASSERT_EQ(hull.inputIndex.size(), hull.mesh.vertexCount());
    for (std::uint32_t v = 0; v < hull.mesh.vertexCount(); ++v) {
        EXPECT_EQ(test::exactOf(hull.mesh, v), test::exactOf(input, hull.inputIndex[v]));
    }
}

TEST_P(ConvexHull, CubeWithFacePointsHasSixSquareFaces) {
    // Corners, face centres, edge midpoints and an interior point: only the corners are
    // extreme and each face's triangles merge into one square.
    PointSet ps = exactPoints({{"-1", "-1", "-1"},
                               {"1", "-1", "-1"},
                               {"-1", "1", "-1"},
                               {"1", "1", "-1"},
                               {"-1", "-1", "1"},
                               {"1", "-1", "1"},
                               {"-1", "1", "1"},
                               {"1", "1", "1"},
                               {"0", "0", "1"},
                               {"0", "0", "-1"},
                               {"1", "0", "0"},
                               {"0", "1", "0"},
                               {"1", "1", "0"},
                               {"0", "-1", "-1"},
                               {"1/3", "1/7", "0"},
                               {"1/2", "1/3", "1"}});
    const auto hull = convexHull(ps, GetParam());
    expectConvexHullOf(hull, ps);
    EXPECT_EQ(hull.mesh.vertexCount(), 8u);
    ASSERT_EQ(hull.mesh.faces.size(), 6u);
    for (const auto& f : hull.mesh.faces) {
        EXPECT_EQ(f.size(), 4u);
    }
}

TEST_P(ConvexHull, TetrahedronWithDuplicates) {
    PointSet ps = exactPoints({{"0", "0", "0"},
                               {"1", "0", "0"},
                               {"0", "1", "0"},
                               {"0", "0", "1"},
                               {"1", "0", "0"},
                               {"0", "0", "0"}});
    const auto hull = convexHull(ps, GetParam());
    expectConvexHullOf(hull, ps);
    EXPECT_EQ(hull.mesh.vertexCount(), 4u);
    EXPECT_EQ(hull.mesh.faces.size(), 4u);
    EXPECT_NE(hull.message.find("2 duplicate"), std::string::npos) << hull.message;
}

TEST_P(ConvexHull, RandomSpherePointsAllExtreme) {
    const auto points = pointsOf(randomPoints({PointDomain::Sphere, 200, 1.0, 3}).mesh);
    const auto hull = convexHull(points, GetParam());
    expectConvexHullOf(hull, points);
    EXPECT_GT(hull.mesh.vertexCount(), 150u);
}

TEST_P(ConvexHull, RandomBoxPointsContainEveryInput) {
    const auto points = pointsOf(randomPoints({PointDomain::Box, 300, 2.0, 9}).mesh);
    expectConvexHullOf(convexHull(points, GetParam()), points);
}

TEST_P(ConvexHull, ExactRationalInputStaysExact) {
    // 1/3 has no double: the exact kernel must still see a flat face through it.
    PointSet ps = exactPoints({{"0", "0", "0"},
                               {"1/3", "0", "0"},
                               {"0", "1/3", "0"},
                               {"1/3", "1/3", "0"},
                               {"0", "0", "1/3"},
                               {"1/3", "0", "1/3"},
                               {"0", "1/3", "1/3"},
                               {"1/3", "1/3", "1/3"}});
    const auto hull = convexHull(ps, GetParam());
    expectConvexHullOf(hull, ps);
    EXPECT_EQ(hull.mesh.faces.size(), 6u);
    EXPECT_EQ(hull.mesh.exact[hull.mesh.vertexCount() - 1].x, "1/3");
}

TEST_P(ConvexHull, EmptyInput) {
    const auto hull = convexHull({}, GetParam());
    EXPECT_EQ(hull.dimension, -1);
    EXPECT_EQ(hull.mesh.vertexCount(), 0u);
    EXPECT_NE(hull.message.find("no points"), std::string::npos);
}

TEST_P(ConvexHull, SinglePointAndCoincidentPoints) {
    const auto hull = convexHull(exactPoints({{"1/2", "2", "3"}, {"1/2", "2", "3"}}), GetParam());
    EXPECT_EQ(hull.dimension, 0);
    EXPECT_EQ(hull.mesh.vertexCount(), 1u);
    EXPECT_EQ(hull.mesh.exact[0].x, "1/2");
    EXPECT_NE(hull.message.find("single point"), std::string::npos);
}

TEST_P(ConvexHull, CollinearPointsGiveTheSegment) {
    const auto hull = convexHull(
        exactPoints({{"1", "1", "1"}, {"0", "0", "0"}, {"3", "3", "3"}, {"-1", "-1", "-1"}}),
        GetParam());
    EXPECT_EQ(hull.dimension, 1);
    ASSERT_EQ(hull.mesh.vertexCount(), 2u);
    EXPECT_EQ(hull.mesh.edges.size(), 1u);
    EXPECT_EQ(hull.mesh.exact[0].x, "-1");
    EXPECT_EQ(hull.mesh.exact[1].x, "3");
    EXPECT_NE(hull.message.find("segment"), std::string::npos);
}

TEST_P(ConvexHull, CoplanarPointsGiveThePolygon) {
    // The plane x + y + z = 1: (1/4, 1/4, 1/2) is interior, (1, 0, 0) and (1/2, 1/2, 0)
    // lie on the edge from (0, 1, 0) to (2, -1, 0), so the polygon is a triangle. (Dyadic
    // coordinates, so the doubles of the inexact kernel are coplanar too.)
    const auto ps = exactPoints({{"1", "0", "0"},
                                 {"0", "1", "0"},
                                 {"0", "0", "1"},
                                 {"1/4", "1/4", "1/2"},
                                 {"1/2", "1/2", "0"},
                                 {"2", "-1", "0"}});
    const auto hull = convexHull(ps, GetParam());
    EXPECT_EQ(hull.dimension, 2);
    ASSERT_EQ(hull.mesh.faces.size(), 1u);
    EXPECT_EQ(hull.mesh.faces[0].size(), 3u);
    EXPECT_EQ(hull.mesh.validate(), "");
    EXPECT_NE(hull.message.find("polygon"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(BothKernels, ConvexHull, ::testing::Values(Kernel::Exact, Kernel::Inexact),
                         [](const auto& testInfo) {
                             return testInfo.param == Kernel::Exact ? "Epeck" : "Epick";
                         });

TEST(ConvexHullBench, BareHullCountsTheSameVertices) {
    const auto points = pointsOf(randomPoints({PointDomain::Ball, 1000, 1.0, 5}).mesh);
    const auto hull = convexHull(points, Kernel::Exact);
    EXPECT_EQ(bareCgalHullVertexCount(points, Kernel::Exact), hull.mesh.vertexCount());
    EXPECT_EQ(bareCgalHullVertexCount(points, Kernel::Inexact), hull.mesh.vertexCount());
}

}  // namespace
}  // namespace nb::ops
