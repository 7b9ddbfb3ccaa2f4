#include <gtest/gtest.h>

#include <set>

#include "exact_check.h"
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

class Delaunay : public ::testing::TestWithParam<Kernel> {};

// No vertex lies strictly inside any triangle's circumcircle; every triangle is
// counter-clockwise seen from +z; the triangulation is a planar disc (V - E + F = 1).
void expectDelaunay(const TriangulationResult& dt) {
    const auto& m = dt.mesh;
    EXPECT_EQ(m.validate(), "");
    for (const auto& f : m.faces) {
        const auto a = test::exactOf(m, f[0]), b = test::exactOf(m, f[1]),
                   c = test::exactOf(m, f[2]);
        const test::Q3 up = {a[0], a[1], a[2] + 1};
        EXPECT_GT(test::orient(a, b, c, up), 0) << "triangle is not counter-clockwise";
        for (std::uint32_t v = 0; v < m.vertexCount(); ++v) {
            EXPECT_LE(test::inCircle(a, b, c, test::exactOf(m, v)), 0)
                << "vertex " << v << " inside a circumcircle";
        }
    }
    if (dt.dimension == 2) {
        EXPECT_EQ(static_cast<long>(m.vertexCount()) - static_cast<long>(m.edgeCount()) +
                      static_cast<long>(m.faces.size()),
                  1);
    }
}

TEST_P(Delaunay, RandomDiscPointsHaveEmptyCircumcircles) {
    const auto points = pointsOf(randomPoints({PointDomain::Disc, 150, 1.0, 11}).mesh);
    const auto dt = delaunay2(points, GetParam());
    EXPECT_EQ(dt.dimension, 2);
    expectDelaunay(dt);
}

TEST_P(Delaunay, ProjectsToTheXyPlane) {
    const auto points = pointsOf(randomPoints({PointDomain::Ball, 60, 1.0, 2}).mesh);
    const auto dt = delaunay2(points, GetParam());
    expectDelaunay(dt);
    for (std::uint32_t v = 0; v < dt.mesh.vertexCount(); ++v) {
        EXPECT_EQ(test::exactOf(dt.mesh, v)[2], 0);
        EXPECT_EQ(test::exactOf(dt.mesh, v)[0], test::exactOf(points, dt.inputIndex[v])[0]);
    }
}

TEST_P(Delaunay, CocircularGridIsStillDelaunay) {
    std::vector<std::array<const char*, 3>> grid;
    static const char* kCoord[] = {"0", "1/3", "2/3", "1"};
    for (auto x : kCoord) {
        for (auto y : kCoord) {
            grid.push_back({x, y, "5"});
        }
    }
    const auto dt = delaunay2(exactPoints(grid), GetParam());
    EXPECT_EQ(dt.mesh.faces.size(), 18u);
    expectDelaunay(dt);
}

TEST_P(Delaunay, CollinearPointsGiveAPath) {
    const auto dt =
        delaunay2(exactPoints({{"2", "2", "0"}, {"0", "0", "0"}, {"1", "1", "7"}, {"3", "3", "1"}}),
                  GetParam());
    EXPECT_EQ(dt.dimension, 1);
    EXPECT_TRUE(dt.mesh.faces.empty());
    EXPECT_EQ(dt.mesh.edges.size(), 3u);
    EXPECT_EQ(dt.mesh.validate(), "");
    EXPECT_NE(dt.message.find("collinear"), std::string::npos);
}

TEST_P(Delaunay, DuplicatesMergedAndDegenerateSizes) {
    const auto dup =
        delaunay2(exactPoints({{"0", "0", "1"}, {"0", "0", "2"}, {"1", "0", "0"}, {"0", "1", "0"}}),
                  GetParam());
    EXPECT_EQ(dup.mesh.vertexCount(), 3u);
    EXPECT_EQ(dup.mesh.faces.size(), 1u);
    EXPECT_EQ(dup.inputIndex[0], 0u);  // the first of the duplicates is kept
    EXPECT_NE(dup.message.find("1 point"), std::string::npos) << dup.message;

    const auto single = delaunay2(exactPoints({{"1/2", "1/2", "0"}}), GetParam());
    EXPECT_EQ(single.dimension, 0);
    EXPECT_EQ(single.mesh.vertexCount(), 1u);
    const auto none = delaunay2({}, GetParam());
    EXPECT_EQ(none.dimension, -1);
    EXPECT_EQ(none.mesh.vertexCount(), 0u);
}

INSTANTIATE_TEST_SUITE_P(BothKernels, Delaunay, ::testing::Values(Kernel::Exact, Kernel::Inexact),
                         [](const auto& testInfo) {
                             return testInfo.param == Kernel::Exact ? "Epeck" : "Epick";
                         });

class Delaunay3 : public ::testing::TestWithParam<Kernel> {};

TEST_P(Delaunay3, RandomBallPointsHaveEmptySpheresAndFillTheHull) {
    const auto points = pointsOf(randomPoints({PointDomain::Ball, 40, 1.0, 5}).mesh);
    const auto dt = delaunay3(points, GetParam());
    ASSERT_EQ(dt.dimension, 3);
    ASSERT_GT(dt.cells.size(), 40u);
    EXPECT_TRUE(dt.message.empty()) << dt.message;
    mpq_class volume = 0;
    for (const auto& cell : dt.cells) {
        const auto a = test::exactOf(points, cell[0]), b = test::exactOf(points, cell[1]),
                   c = test::exactOf(points, cell[2]), d = test::exactOf(points, cell[3]);
        ASSERT_GT(test::orient(a, b, c, d), 0) << "a tetrahedron is not positively oriented";
        volume += test::dot(test::cross(test::sub(b, a), test::sub(c, a)), test::sub(d, a));
        // The centroid is inside the tetrahedron, so inside its sphere: no input point may
        // have that sign (on the sphere, 0, is allowed).
        test::Q3 centroid;
        for (int k = 0; k < 3; ++k) {
            centroid[k] = (a[k] + b[k] + c[k] + d[k]) / 4;
        }
        const int inside = test::liftedSign(a, b, c, d, centroid);
        ASSERT_NE(inside, 0);
        for (std::uint32_t v = 0; v < points.size(); ++v) {
            EXPECT_NE(test::liftedSign(a, b, c, d, test::exactOf(points, v)), inside)
                << "point " << v << " inside the sphere of a tetrahedron";
        }
    }
    // The tetrahedra tile the convex hull: their volumes add up to the hull's.
    const auto hull = convexHull(points, Kernel::Exact);
    mpq_class hullVolume = 0;
    const auto o = test::exactOf(hull.mesh, 0);
    for (const auto& f : hull.mesh.faces) {
        for (std::size_t k = 1; k + 1 < f.size(); ++k) {
            const auto p = test::exactOf(hull.mesh, f[0]), q = test::exactOf(hull.mesh, f[k]),
                       r = test::exactOf(hull.mesh, f[k + 1]);
            hullVolume += test::dot(test::cross(test::sub(q, p), test::sub(r, p)), test::sub(p, o));
        }
    }
    EXPECT_EQ(volume, hullVolume);
}

TEST_P(Delaunay3, DegenerateInputSaysWhatItSpans) {
    const auto flat =
        exactPoints({{"0", "0", "0"}, {"1", "0", "0"}, {"0", "1", "0"}, {"1", "1", "0"}});
    const auto plane = delaunay3(flat, GetParam());
    EXPECT_EQ(plane.dimension, 2);
    EXPECT_TRUE(plane.cells.empty());
    EXPECT_NE(plane.message.find("span a plane"), std::string::npos) << plane.message;
    const auto twice = exactPoints(
        {{"0", "0", "0"}, {"1", "0", "0"}, {"0", "1", "0"}, {"0", "0", "1"}, {"1", "0", "0"}});
    const auto merged = delaunay3(twice, GetParam());
    EXPECT_EQ(merged.dimension, 3);
    EXPECT_EQ(merged.cells.size(), 1u);
    EXPECT_NE(merged.message.find("1 equal point(s) merged"), std::string::npos) << merged.message;
    const auto none = delaunay3({}, GetParam());
    EXPECT_EQ(none.dimension, -1);
    EXPECT_TRUE(none.cells.empty());
}

INSTANTIATE_TEST_SUITE_P(BothKernels, Delaunay3, ::testing::Values(Kernel::Exact, Kernel::Inexact),
                         [](const auto& testInfo) {
                             return testInfo.param == Kernel::Exact ? "Epeck" : "Epick";
                         });

mpq_class area2(const PolyMesh& m, const std::vector<std::uint32_t>& f) {
    mpq_class a = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const auto p = test::exactOf(m, f[k]), n = test::exactOf(m, f[(k + 1) % f.size()]);
        a += p[0] * n[1] - p[1] * n[0];
    }
    return a;
}

TEST(Voronoi, ExactCellsTileTheBoxAndHoldTheirNearestPoints) {
    const auto sites = pointsOf(randomPoints({PointDomain::Disc, 40, 1.0, 4}).mesh);
    const auto vd = voronoi2(sites, Kernel::Exact);
    const auto& m = vd.mesh;
    EXPECT_EQ(m.validate(), "");
    ASSERT_EQ(m.faces.size(), 40u);
    ASSERT_EQ(m.faceColors.size(), 40u);
    ASSERT_TRUE(m.hasExact());
    // Cells are counter-clockwise, and their areas add up to the box's exactly.
    mpq_class minX = 0, maxX = 0, minY = 0, maxY = 0, total = 0;
    bool first = true;
    for (std::uint32_t v = 0; v < m.vertexCount(); ++v) {
        const auto p = test::exactOf(m, v);
        if (first || p[0] < minX)
            minX = p[0];
        if (first || p[0] > maxX)
            maxX = p[0];
        if (first || p[1] < minY)
            minY = p[1];
        if (first || p[1] > maxY)
            maxY = p[1];
        first = false;
    }
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const auto a = area2(m, m.faces[f]);
        EXPECT_GT(a, 0);
        total += a;
        // Every corner of the cell is at least as near to its site as to any other site.
        const auto s = test::exactOf(sites, vd.siteOfFace[f]);
        for (auto v : m.faces[f]) {
            const auto p = test::exactOf(m, v);
            const mpq_class ds = (p[0] - s[0]) * (p[0] - s[0]) + (p[1] - s[1]) * (p[1] - s[1]);
            for (std::uint32_t t = 0; t < sites.size(); ++t) {
                const auto o = test::exactOf(sites, t);
                const mpq_class dt = (p[0] - o[0]) * (p[0] - o[0]) + (p[1] - o[1]) * (p[1] - o[1]);
                EXPECT_LE(ds, dt);
            }
        }
    }
    EXPECT_EQ(total, 2 * (maxX - minX) * (maxY - minY));
    // Cells share vertices: an interior Voronoi vertex belongs to at least three cells.
    std::vector<int> uses(m.vertexCount(), 0);
    for (const auto& f : m.faces) {
        for (auto v : f) {
            ++uses[v];
        }
    }
    EXPECT_GT(std::count_if(uses.begin(), uses.end(), [](int u) { return u >= 3; }), 20);
}

TEST(Voronoi, InexactCellsShareVerticesToo) {
    const auto sites = pointsOf(randomPoints({PointDomain::Box, 30, 1.0, 6}).mesh);
    const auto exact = voronoi2(sites, Kernel::Exact);
    const auto inexact = voronoi2(sites, Kernel::Inexact);
    EXPECT_EQ(inexact.mesh.validate(), "");
    EXPECT_FALSE(inexact.mesh.hasExact());
    EXPECT_EQ(inexact.mesh.faces.size(), exact.mesh.faces.size());
    EXPECT_EQ(inexact.mesh.vertexCount(), exact.mesh.vertexCount());
}

TEST(Voronoi, DegenerateSites) {
    for (auto kernel : {Kernel::Exact, Kernel::Inexact}) {
        EXPECT_EQ(voronoi2({}, kernel).mesh.faces.size(), 0u);
        const auto one = voronoi2(exactPoints({{"1", "2", "3"}}), kernel);
        ASSERT_EQ(one.mesh.faces.size(), 1u);  // the whole box
        EXPECT_EQ(one.mesh.faces[0].size(), 4u);
        const auto line = voronoi2(
            exactPoints({{"0", "0", "0"}, {"1", "0", "0"}, {"2", "0", "0"}, {"2", "0", "9"}}),
            kernel);
        EXPECT_EQ(line.mesh.faces.size(), 3u);  // strips, one duplicate merged
        EXPECT_NE(line.message.find("duplicate"), std::string::npos);
        EXPECT_EQ(line.mesh.validate(), "");
    }
}

}  // namespace
}  // namespace nb::ops
