// Surface_mesh, Polyhedron_3, point ranges and the generic half-edge adapter (the layer
// the LEDA adapter is built on), with the inexact and the exact kernel.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <gtest/gtest.h>

#include <vector>

#include "nb/cgal/point_range.h"
#include "nb/cgal/polyhedron_3.h"
#include "nb/cgal/surface_mesh.h"
#include "nb/testing.h"

namespace nb {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

template <class K>
class MeshAdapters : public ::testing::Test {};
using Kernels = ::testing::Types<Epick, Epeck>;
TYPED_TEST_SUITE(MeshAdapters, Kernels);

template <class K>
constexpr bool isExact() {
    return std::is_same_v<K, Epeck>;
}

template <class K>
typename K::Point_3 third(int x, int y, int z) {
    return {typename K::FT(x) / 3, typename K::FT(y) / 3, typename K::FT(z) / 3};
}

TYPED_TEST(MeshAdapters, EmptySurfaceMesh) {
    CGAL::Surface_mesh<typename TypeParam::Point_3> mesh;
    cgal::SurfaceMeshAdapter<typename TypeParam::Point_3> adapter;
    const auto report = adapter.update(mesh);
    EXPECT_TRUE(report.complete());
    EXPECT_EQ(adapter.graph().vertexCount(), 0u);
    EXPECT_EQ(adapter.graph().faceCount(), 0u);
}

TYPED_TEST(MeshAdapters, SingleIsolatedVertex) {
    CGAL::Surface_mesh<typename TypeParam::Point_3> mesh;
    mesh.add_vertex(third<TypeParam>(1, 2, 3));
    const Graph g = cgal::toGraph(mesh);
    ASSERT_EQ(g.vertexCount(), 1u);
    EXPECT_EQ(g.edgeCount(), 0u);
    const VertexId v = g.vertices().front();
    EXPECT_NEAR(g.position(v).x, 1.0 / 3.0, 1e-15);
    EXPECT_EQ(g.hasExactPosition(v), isExact<TypeParam>());
}

TYPED_TEST(MeshAdapters, TetrahedronKeepsFacesOrientationAndExactCoordinates) {
    using P = typename TypeParam::Point_3;
    CGAL::Surface_mesh<P> mesh;
    CGAL::make_tetrahedron(third<TypeParam>(0, 0, 0), third<TypeParam>(1, 0, 0),
                           third<TypeParam>(0, 1, 0), third<TypeParam>(0, 0, 1), mesh);
    cgal::SurfaceMeshAdapter<P> adapter;
    ASSERT_TRUE(adapter.update(mesh).complete());
    const Graph& g = adapter.graph();
    EXPECT_EQ(g.vertexCount(), 4u);
    EXPECT_EQ(g.edgeCount(), 6u);
    ASSERT_EQ(g.faceCount(), 4u);
    // Each CGAL face appears with the same cycle (Surface_mesh vertex i -> graph vertex i
    // on a fresh adapter, since both count from 0).
    for (auto f : mesh.faces()) {
        std::vector<VertexId> cycle;
        for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
            cycle.push_back(VertexId(static_cast<std::uint32_t>(v.idx())));
        }
        EXPECT_TRUE(g.leftFace(cycle[0], cycle[1]).has_value());
        EXPECT_TRUE(g.leftFace(cycle[1], cycle[2]).has_value());
    }
    const VertexId v1(1);
    if constexpr (isExact<TypeParam>()) {
        ASSERT_TRUE(g.hasExactPosition(v1));
        EXPECT_EQ(g.exactPosition(v1)->x.text(), "1/3");
        EXPECT_EQ(g.exactPosition(v1)->y.text(), "0");
    } else {
        EXPECT_FALSE(g.hasExactPosition(v1));
        EXPECT_EQ(g.position(v1).x, 1.0 / 3.0);
    }
}

TYPED_TEST(MeshAdapters, RepeatedUpdatesSendOnlyTheChange) {
    using P = typename TypeParam::Point_3;
    CGAL::Surface_mesh<P> mesh;
    CGAL::make_icosahedron(mesh, P(0, 0, 0), typename TypeParam::FT(2));
    cgal::SurfaceMeshAdapter<P> adapter;
    ASSERT_TRUE(adapter.update(mesh).complete());
    testing::MeshUpdateEncoder encoder;
    const auto full = encoder.updateBytes(adapter.graph());
    ASSERT_TRUE(full.ok());
    EXPECT_GT(full.value(), 12u * 24u);

    // Nothing changed: nothing to send.
    adapter.update(mesh);
    EXPECT_EQ(adapter.graph().pendingChangeCount(), 0u);
    EXPECT_EQ(encoder.updateBytes(adapter.graph()).value(), 0u);

    // One vertex moves: one small VertexMoves update, ids unchanged.
    const auto ids = adapter.graph().vertices();
    auto v = *mesh.vertices().begin();
    mesh.point(v) = third<TypeParam>(7, 8, 9);
    adapter.update(mesh);
    EXPECT_EQ(adapter.graph().vertices(), ids);
    const auto moved = encoder.updateBytes(adapter.graph());
    ASSERT_TRUE(moved.ok());
    EXPECT_GT(moved.value(), 0u);
    EXPECT_LT(moved.value(), isExact<TypeParam>() ? 120u : 64u);

    // A face removed: the graph loses exactly that face (its edges stay on neighbours).
    CGAL::Euler::remove_face(mesh.halfedge(*mesh.faces().begin()), mesh);
    const auto report = adapter.update(mesh);
    EXPECT_TRUE(report.complete()) << report.firstProblem;
    EXPECT_EQ(adapter.graph().faceCount(), 19u);
    EXPECT_EQ(adapter.graph().edgeCount(), 30u);
}

TYPED_TEST(MeshAdapters, PolyhedronCubeHasQuadFaces) {
    using P = typename TypeParam::Point_3;
    CGAL::Polyhedron_3<TypeParam> poly;
    CGAL::make_hexahedron(P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(0, 0, 1),
                          P(1, 0, 1), third<TypeParam>(3, 3, 3), poly);
    cgal::PolyhedronAdapter<CGAL::Polyhedron_3<TypeParam>> adapter;
    ASSERT_TRUE(adapter.update(poly).complete());
    const Graph& g = adapter.graph();
    EXPECT_EQ(g.vertexCount(), 8u);
    EXPECT_EQ(g.edgeCount(), 12u);
    ASSERT_EQ(g.faceCount(), 6u);
    for (FaceId f : g.faces()) {
        EXPECT_EQ(g.faceVertices(f).size(), 4u);
    }
    // Updating an unchanged polyhedron changes nothing.
    adapter.update(poly);
    EXPECT_EQ(adapter.graph().pendingChangeCount(), g.pendingChangeCount());
    EXPECT_EQ(cgal::toGraph(poly).faceCount(), 6u);
}

TYPED_TEST(MeshAdapters, EmptyPolyhedron) {
    CGAL::Polyhedron_3<TypeParam> poly;
    EXPECT_EQ(cgal::toGraph(poly).vertexCount(), 0u);
}

TYPED_TEST(MeshAdapters, PointRangesWithDuplicatesGrowAndMove) {
    using P3 = typename TypeParam::Point_3;
    std::vector<P3> points = {third<TypeParam>(1, 1, 1), third<TypeParam>(1, 1, 1)};
    cgal::PointRangeAdapter adapter;
    adapter.update(points);
    ASSERT_EQ(adapter.graph().vertexCount(), 2u);  // duplicates are distinct points
    points.push_back(third<TypeParam>(-1, 0, 2));
    adapter.update(points);
    EXPECT_EQ(adapter.graph().vertexCount(), 3u);
    EXPECT_TRUE(adapter.graph().contains(VertexId(0)));
    points.erase(points.begin());
    adapter.update(points);  // keyed by index: vertex 2 goes, 0 and 1 move
    EXPECT_EQ(adapter.graph().vertexCount(), 2u);
    EXPECT_FALSE(adapter.graph().contains(VertexId(2)));
    if constexpr (isExact<TypeParam>()) {
        EXPECT_EQ(adapter.graph().exactPosition(VertexId(1))->x.text(), "-1/3");
        EXPECT_EQ(adapter.graph().exactPosition(VertexId(1))->z.text(), "2/3");
    }
    std::vector<typename TypeParam::Point_2> flat = {{0.5, 0.25}};
    const Graph g = cgal::pointsToGraph(flat);
    ASSERT_EQ(g.vertexCount(), 1u);
    EXPECT_EQ(g.position(VertexId(0)), (Vec3{0.5, 0.25, 0.0}));
    if constexpr (isExact<TypeParam>()) {
        EXPECT_EQ(g.exactPosition(VertexId(0))->y.text(), "1/4");
    }
}

TEST(ExactCoordinates, LongRationalsReachTheGraphDigitForDigit) {
    // 1/3 + 10^-30: far beyond a double, kept exactly.
    Epeck::FT tiny = 1;
    for (int i = 0; i < 30; ++i) {
        tiny /= 10;
    }
    const Epeck::FT x = Epeck::FT(1) / 3 + tiny;
    const auto r = cgal::exactRational(x);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->text(), "1000000000000000000000000000003/3000000000000000000000000000000");
    EXPECT_FALSE(cgal::exactRational(0.5).has_value());  // an inexact number type
}

// A LEDA-like map written by hand: darts with reversals and face successors, and one
// dart without reversal (a free edge). It exercises HalfEdgeAdapter the way the LEDA
// GRAPH traits do.
struct ToyMap {
    struct Dart {
        int source, target, twin, next;
    };
    std::vector<adapters::VertexPosition> nodes;
    std::vector<Dart> darts;

    template <class F>
    void forEachVertex(F f) const {
        for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
            f(i);
        }
    }
    template <class F>
    void forEachDart(F f) const {
        for (int i = 0; i < static_cast<int>(darts.size()); ++i) {
            f(i);
        }
    }
    std::uint64_t vertexKey(int v) const { return static_cast<std::uint64_t>(v); }
    std::uint64_t dartKey(int d) const { return static_cast<std::uint64_t>(d); }
    adapters::VertexPosition position(int v) const { return nodes[v]; }
    int source(int d) const { return darts[d].source; }
    int target(int d) const { return darts[d].target; }
    int next(int d) const { return darts[d].next; }
    int twin(int d) const { return darts[d].twin < 0 ? d : darts[d].twin; }
    bool inFace(int d) const { return darts[d].twin >= 0; }
};

TEST(HalfEdgeAdapter, MapWithFaceCyclesAndAFreeEdge) {
    ToyMap map;
    for (int i = 0; i < 4; ++i) {
        map.nodes.push_back({{}, ExactPoint3{Rational(i), Rational(1, 3), Rational(0)}});
    }
    // Triangle 0-1-2 (both sides are face cycles, like a LEDA planar map) and a dart 2->3
    // without reversal.
    map.darts = {{0, 1, 3, 1}, {1, 2, 4, 2}, {2, 0, 5, 0},  {1, 0, 0, 5},
                 {2, 1, 1, 3}, {0, 2, 2, 4}, {2, 3, -1, -1}};
    adapters::HalfEdgeAdapter<ToyMap> adapter;
    const auto report = adapter.update(map);
    EXPECT_TRUE(report.complete()) << report.firstProblem;
    const Graph& g = adapter.graph();
    EXPECT_EQ(g.vertexCount(), 4u);
    EXPECT_EQ(g.faceCount(), 2u);  // inner and outer cycle
    EXPECT_EQ(g.edgeCount(), 4u);
    EXPECT_TRUE(g.findEdge(VertexId(2), VertexId(3)).has_value());
    EXPECT_EQ(g.exactPosition(VertexId(3))->y.text(), "1/3");
    EXPECT_EQ(g.position(VertexId(3)).x, 3.0);
}

}  // namespace
}  // namespace nb
