// 2-D Delaunay triangulations as plane graphs, 3-D triangulations (cells as tetrahedra)
// and bounded Voronoi diagrams, with the inexact and the exact kernel.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <random>
#include <set>

#include "nb/cgal/point_range.h"
#include "nb/cgal/triangulation_2.h"
#include "nb/cgal/triangulation_3.h"
#include "nb/cgal/voronoi_2.h"
#include "nb/testing.h"

namespace nb {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

template <class K>
class TriangulationAdapters : public ::testing::Test {};
using Kernels = ::testing::Types<Epick, Epeck>;
TYPED_TEST_SUITE(TriangulationAdapters, Kernels);

template <class K>
constexpr bool isExact() {
    return std::is_same_v<K, Epeck>;
}

template <class K>
std::vector<typename K::Point_2> randomPoints2(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> coord(-1000, 1000);
    std::vector<typename K::Point_2> out;
    for (int i = 0; i < n; ++i) {
        // Rational coordinates (k/7) that no double holds exactly.
        out.emplace_back(typename K::FT(coord(rng)) / 7, typename K::FT(coord(rng)) / 7);
    }
    return out;
}

TYPED_TEST(TriangulationAdapters, DelaunayDegenerateInputs) {
    using DT = CGAL::Delaunay_triangulation_2<TypeParam>;
    using P = typename TypeParam::Point_2;
    DT dt;
    cgal::Triangulation2Adapter<DT> adapter;
    adapter.update(dt);  // empty
    EXPECT_EQ(adapter.graph().vertexCount(), 0u);

    dt.insert(P(1, 2));  // single point
    adapter.update(dt);
    EXPECT_EQ(adapter.graph().vertexCount(), 1u);
    EXPECT_EQ(adapter.graph().edgeCount(), 0u);

    dt.insert(P(1, 2));  // a duplicate is merged by the triangulation
    dt.insert(P(2, 3));
    dt.insert(P(3, 4));  // collinear: a path of edges, no faces
    adapter.update(dt);
    EXPECT_EQ(adapter.graph().vertexCount(), 3u);
    EXPECT_EQ(adapter.graph().edgeCount(), 2u);
    EXPECT_EQ(adapter.graph().faceCount(), 0u);

    dt.insert(P(3, 2));  // now two-dimensional: the path's edges become triangle edges
    const auto report = adapter.update(dt);
    EXPECT_TRUE(report.complete()) << report.firstProblem;
    EXPECT_EQ(adapter.graph().faceCount(), 2u);
    EXPECT_EQ(adapter.graph().edgeCount(), 5u);
}

TYPED_TEST(TriangulationAdapters, DelaunayFacesCounterClockwiseWithExactCoordinates) {
    using DT = CGAL::Delaunay_triangulation_2<TypeParam>;
    const auto points = randomPoints2<TypeParam>(200, 5);
    DT dt(points.begin(), points.end());
    const Graph g = cgal::triangulation2ToGraph(dt);
    EXPECT_EQ(g.vertexCount(), dt.number_of_vertices());
    EXPECT_EQ(g.faceCount(), dt.number_of_faces());
    for (FaceId f : g.faces()) {
        const auto c = g.faceVertices(f);
        ASSERT_EQ(c.size(), 3u);
        const Vec3 a = g.position(c[0]), b = g.position(c[1]), d = g.position(c[2]);
        EXPECT_GT((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x), 0.0);
    }
    const VertexId v = g.vertices().front();
    EXPECT_EQ(g.hasExactPosition(v), isExact<TypeParam>());
    if constexpr (isExact<TypeParam>()) {
        const auto e = g.exactPosition(v);
        EXPECT_NE(e->x.text().find("/7"), std::string::npos) << e->x.text();
        EXPECT_EQ(e->z.text(), "0");
    }
}

TYPED_TEST(TriangulationAdapters, InsertingAPointSendsALocalDiff) {
    using DT = CGAL::Delaunay_triangulation_2<TypeParam>;
    const auto points = randomPoints2<TypeParam>(300, 8);
    DT dt(points.begin(), points.end());
    cgal::Triangulation2Adapter<DT> adapter;
    adapter.update(dt);
    testing::MeshUpdateEncoder encoder;
    const auto full = encoder.updateBytes(adapter.graph()).value();
    dt.insert(typename TypeParam::Point_2(typename TypeParam::FT(1) / 3, 0));
    adapter.update(dt);
    const auto diff = encoder.updateBytes(adapter.graph()).value();
    EXPECT_GT(diff, 0u);
    EXPECT_LT(diff * 20, full);  // a handful of triangles, not the whole triangulation
}

TYPED_TEST(TriangulationAdapters, Triangulation3CellsAreClosedOutwardTetrahedra) {
    using T3 = CGAL::Delaunay_triangulation_3<TypeParam>;
    using P = typename TypeParam::Point_3;
    std::vector<P> points = {P(0, 0, 0), P(3, 0, 0), P(0, 3, 0),
                             P(0, 0, 3), P(3, 3, 3), P(1, 1, 1)};
    T3 t(points.begin(), points.end());
    cgal::Triangulation3Adapter<T3> adapter(cgal::Triangulation3Mode::Cells, 0.25);
    ASSERT_TRUE(adapter.update(t).complete());
    const Graph& g = adapter.graph();
    EXPECT_EQ(g.vertexCount(), 4 * t.number_of_finite_cells());
    EXPECT_EQ(g.faceCount(), 4 * t.number_of_finite_cells());
    EXPECT_EQ(g.edgeCount(), 6 * t.number_of_finite_cells());
    // Each face's normal points away from its tetrahedron's centroid.
    for (FaceId f : g.faces()) {
        const auto c = g.faceVertices(f);
        const Vec3 a = g.position(c[0]), b = g.position(c[1]), d = g.position(c[2]);
        const Vec3 u{b.x - a.x, b.y - a.y, b.z - a.z}, w{d.x - a.x, d.y - a.y, d.z - a.z};
        const Vec3 n{u.y * w.z - u.z * w.y, u.z * w.x - u.x * w.z, u.x * w.y - u.y * w.x};
        // The fourth corner of the cell: the other vertex of an adjacent face of this cell.
        std::set<std::uint32_t> corners({c[0].value(), c[1].value(), c[2].value()});
        const std::uint32_t cell = c[0].value() / 4;
        VertexId fourth;
        for (std::uint32_t k = 0; k < 4; ++k) {
            if (!corners.count(cell * 4 + k)) {
                fourth = VertexId(cell * 4 + k);
            }
        }
        ASSERT_TRUE(fourth.isValid());
        const Vec3 q = g.position(fourth);
        EXPECT_LT(n.x * (q.x - a.x) + n.y * (q.y - a.y) + n.z * (q.z - a.z), 0.0);
    }
    if constexpr (isExact<TypeParam>()) {
        // Shrunk corners are exact: 3/4 of the way from the centroid, rational.
        for (VertexId v : g.vertices()) {
            ASSERT_TRUE(g.hasExactPosition(v));
        }
    }
}

TYPED_TEST(TriangulationAdapters, Triangulation3LowerDimensionsAndEdgesMode) {
    using T3 = CGAL::Delaunay_triangulation_3<TypeParam>;
    using P = typename TypeParam::Point_3;
    T3 t;
    cgal::Triangulation3Adapter<T3> adapter;
    adapter.update(t);
    EXPECT_EQ(adapter.graph().vertexCount(), 0u);
    t.insert(P(0, 0, 0));
    t.insert(P(1, 0, 0));
    t.insert(P(0, 1, 0));
    t.insert(P(1, 1, 0));  // coplanar: dimension 2, shown as edges
    adapter.update(t);
    EXPECT_EQ(t.dimension(), 2);
    EXPECT_EQ(adapter.graph().vertexCount(), 4u);
    EXPECT_EQ(adapter.graph().edgeCount(), 5u);
    EXPECT_EQ(adapter.graph().faceCount(), 0u);
    t.insert(P(0, 0, 1));
    cgal::Triangulation3Adapter<T3> edges(cgal::Triangulation3Mode::Edges);
    edges.update(t);
    EXPECT_EQ(edges.graph().vertexCount(), 5u);
    EXPECT_EQ(edges.graph().edgeCount(), t.number_of_finite_edges());
}

TYPED_TEST(TriangulationAdapters, Triangulation3CornersHiddenAndTheOneShotConversion) {
    using T3 = CGAL::Delaunay_triangulation_3<TypeParam>;
    using P = typename TypeParam::Point_3;
    std::vector<P> points = {P(0, 0, 0), P(3, 0, 0), P(0, 3, 0),
                             P(0, 0, 3), P(3, 3, 3), P(1, 1, 1)};
    T3 t(points.begin(), points.end());
    cgal::Triangulation3Adapter<T3> adapter(cgal::Triangulation3Mode::Cells, 0.25);
    adapter.setCornersVisible(false);
    ASSERT_TRUE(adapter.update(t).complete());
    testing::MeshUpdateEncoder encoder;
    ASSERT_GT(encoder.updateBytes(adapter.graph()).value(), 0u);
    // Every corner hidden, the tetrahedra's faces and edges still drawn.
    const Graph& g = adapter.graph();
    ASSERT_EQ(g.vertexCount(), 4 * t.number_of_finite_cells());
    for (VertexId v : g.vertices())
        EXPECT_FALSE(g.isVisible(v));
    for (FaceId f : g.faces())
        EXPECT_TRUE(g.isVisible(f));
    // An unchanged triangulation marks nothing: the next update sends no diff.
    adapter.update(t);
    EXPECT_EQ(encoder.updateBytes(adapter.graph()).value(), 0u);
    // Shown again: every corner, and a new cell's corners follow the setting.
    adapter.setCornersVisible(true);
    t.insert(P(5, 5, 5));
    adapter.update(t);
    for (VertexId v : adapter.graph().vertices())
        EXPECT_TRUE(adapter.graph().isVisible(v));

    // The one-shot conversion gives the same graph as an adapter used once, and its report.
    adapters::SyncReport report;
    report.skippedFaces = 99;  // overwritten
    const Graph once =
        cgal::triangulation3ToGraph(t, cgal::Triangulation3Mode::Cells, 0.25, &report);
    EXPECT_TRUE(report.complete());
    EXPECT_EQ(once.vertexCount(), 4 * t.number_of_finite_cells());
    EXPECT_EQ(once.faceCount(), 4 * t.number_of_finite_cells());
    const Graph wire = cgal::triangulation3ToGraph(t, cgal::Triangulation3Mode::Edges);
    EXPECT_EQ(wire.edgeCount(), t.number_of_finite_edges());
    EXPECT_EQ(wire.faceCount(), 0u);
}

TYPED_TEST(TriangulationAdapters, OneShotConversionsHandBackWhatTheySkipped) {
    using DT = CGAL::Delaunay_triangulation_2<TypeParam>;
    const auto points = randomPoints2<TypeParam>(50, 3);
    DT dt(points.begin(), points.end());
    adapters::SyncReport report;
    report.skippedVertices = 7;  // overwritten by a complete conversion
    const Graph g = cgal::triangulation2ToGraph(dt, &report);
    EXPECT_TRUE(report.complete());
    EXPECT_EQ(g.faceCount(), dt.number_of_faces());
    if constexpr (!isExact<TypeParam>()) {
        // A NaN coordinate is refused by the graph and reported, not thrown (the vertex
        // stays, at the origin, so faces that use it stay intact).
        const double nan = std::numeric_limits<double>::quiet_NaN();
        using P = typename TypeParam::Point_3;
        const std::vector<P> cloud = {P(0.0, 0.0, 0.0), P(nan, 1.0, 2.0), P(1.0, 1.0, 1.0)};
        const Graph points3 = cgal::pointsToGraph(cloud, &report);
        EXPECT_EQ(report.skippedVertices, 1u);
        EXPECT_FALSE(report.firstProblem.empty());
        EXPECT_EQ(points3.vertexCount(), 3u);
    }
}

TYPED_TEST(TriangulationAdapters, VoronoiCellsOnePerSiteColouredAndShared) {
    using DT = CGAL::Delaunay_triangulation_2<TypeParam>;
    const auto points = randomPoints2<TypeParam>(40, 3);
    DT dt(points.begin(), points.end());
    cgal::Voronoi2Adapter<DT> adapter;
    ASSERT_TRUE(adapter.update(dt).complete());
    const Graph& g = adapter.graph();
    ASSERT_EQ(g.faceCount(), dt.number_of_vertices());
    std::set<std::uint32_t> colors;
    std::map<std::uint32_t, int> uses;
    for (FaceId f : g.faces()) {
        ASSERT_TRUE(g.color(f).has_value());
        colors.insert(g.color(f)->toRgba8());
        for (VertexId v : g.faceVertices(f)) {
            ++uses[v.value()];
        }
    }
    EXPECT_GT(colors.size(), 10u);
    // Interior Voronoi vertices are shared by three or more cells.
    EXPECT_GT(std::count_if(uses.begin(), uses.end(), [](auto& u) { return u.second >= 3; }), 20);
    if constexpr (isExact<TypeParam>()) {
        for (VertexId v : g.vertices()) {
            ASSERT_TRUE(g.hasExactPosition(v));
        }
    }
    // Moving nothing sends nothing; inserting a site changes cells near it only.
    adapter.update(dt);
    testing::MeshUpdateEncoder encoder;
    const auto full = encoder.updateBytes(adapter.graph()).value();
    adapter.update(dt);
    EXPECT_EQ(encoder.updateBytes(adapter.graph()).value(), 0u);
    adapter.setBox(cgal::voronoiBox(dt, 0.25));
    dt.insert(points[0] + (points[1] - points[0]) / 5);
    adapter.update(dt);
    const auto diff = encoder.updateBytes(adapter.graph()).value();
    EXPECT_GT(diff, 0u);
    EXPECT_LT(diff * 3, full);
}

TYPED_TEST(TriangulationAdapters, VoronoiDegenerateSites) {
    using DT = CGAL::Delaunay_triangulation_2<TypeParam>;
    using P = typename TypeParam::Point_2;
    DT dt;
    cgal::Voronoi2Adapter<DT> adapter;
    adapter.update(dt);
    EXPECT_EQ(adapter.graph().faceCount(), 0u);
    dt.insert(P(5, 5));
    adapter.update(dt);
    EXPECT_EQ(adapter.graph().faceCount(), 1u);  // the whole box
    dt.insert(P(6, 5));
    dt.insert(P(7, 5));  // collinear: strips
    adapter.update(dt);
    EXPECT_EQ(adapter.graph().faceCount(), 3u);
    EXPECT_TRUE(adapter.update(dt).complete());
}

}  // namespace
}  // namespace nb
