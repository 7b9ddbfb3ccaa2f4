// nb::Graph: structure, half-edge faces, rotation systems, attributes, bad arguments.
#include <gtest/gtest.h>

#include <functional>

#include <cmath>
#include <limits>
#include <vector>

#include "nb/graph.h"
#include "test_meshes.h"

namespace nb {
namespace {

Graph square() {
    Graph g;
    g.addVertex(Vec3{0, 0, 0});
    g.addVertex(Vec3{1, 0, 0});
    g.addVertex(Vec3{1, 1, 0});
    g.addVertex(Vec3{0, 1, 0});
    return g;
}

TEST(Graph, IdsAreStableAndTyped) {
    Graph g = square();
    EXPECT_EQ(g.vertexCount(), 4u);
    g.removeVertex(VertexId{1});
    VertexId v = g.addVertex(Vec3{5, 5, 5});
    EXPECT_EQ(v.value(), 4u);  // never reused
    EXPECT_FALSE(g.contains(VertexId{1}));
    EXPECT_EQ(g.position(VertexId{3}), (Vec3{0, 1, 0}));
    g.insertVertex(VertexId{1}, Vec3{9, 9, 9});
    EXPECT_TRUE(g.contains(VertexId{1}));
    EXPECT_THROW(g.insertVertex(VertexId{1}, Vec3{}), Exception);
}

TEST(Graph, FaceCreatesImplicitEdgesInCycleOrder) {
    Graph g = square();
    FaceId f = g.addFace({VertexId{0}, VertexId{1}, VertexId{2}, VertexId{3}});
    EXPECT_EQ(g.edgeCount(), 4u);
    for (std::uint32_t k = 0; k < 4; ++k) {
        auto ends = g.endpoints(EdgeId{k});
        EXPECT_EQ(ends[0].value(), k);
        EXPECT_EQ(ends[1].value(), (k + 1) % 4);
    }
    EXPECT_EQ(g.leftFace(VertexId{0}, VertexId{1}), f);
    EXPECT_EQ(g.leftFace(VertexId{1}, VertexId{0}), std::nullopt);
    // The opposite face reuses the edges.
    FaceId back = g.addFace({VertexId{3}, VertexId{2}, VertexId{1}, VertexId{0}});
    EXPECT_EQ(g.edgeCount(), 4u);
    EXPECT_EQ(g.leftFace(VertexId{1}, VertexId{0}), back);
}

TEST(Graph, RejectsBadFaces) {
    Graph g = square();
    struct Case {
        std::vector<VertexId> cycle;
        ErrorCode code;
    };
    std::vector<Case> cases = {
        {{VertexId{0}, VertexId{1}}, ErrorCode::InvalidArgument},
        {{VertexId{0}, VertexId{1}, VertexId{7}}, ErrorCode::UnknownId},
        {{VertexId{0}, VertexId{1}, VertexId{0}}, ErrorCode::InvalidArgument},
    };
    for (const auto& c : cases) {
        auto r = g.tryAddFace(c.cycle);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, c.code) << r.error().describe();
    }
    EXPECT_EQ(g.faceCount(), 0u);
    EXPECT_EQ(g.edgeCount(), 0u);  // nothing half-done
    g.addFace({VertexId{0}, VertexId{1}, VertexId{2}});
    auto twice = g.tryAddFace(std::vector<VertexId>{VertexId{0}, VertexId{1}, VertexId{3}});
    ASSERT_FALSE(twice.ok());
    EXPECT_NE(twice.error().message.find("0->1"), std::string::npos) << twice.error().message;
    auto missing = g.tryAddFace(std::vector<VertexId>{VertexId{0}, VertexId{2}, VertexId{42}});
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("vertex 42"), std::string::npos);
}

TEST(Graph, RejectsNonFinitePositions) {
    Graph g;
    EXPECT_FALSE(g.tryAddVertex(Vec3{std::nan(""), 0, 0}).ok());
    EXPECT_EQ(g.tryAddVertex(Vec3{INFINITY, 0, 0}).error().code, ErrorCode::NotFinite);
    EXPECT_THROW(g.addVertex(Vec3{0, -INFINITY, 0}), Exception);
    VertexId v = g.addVertex(Vec3{});
    EXPECT_FALSE(g.trySetPosition(v, Vec3{0, 0, std::nan("")}).ok());
    EXPECT_EQ(g.position(v), (Vec3{}));
    EXPECT_EQ(g.trySetPosition(VertexId{99}, Vec3{}).error().code, ErrorCode::UnknownId);
}

TEST(Graph, RemovingCascades) {
    Graph g = test::makeTorus(4, 4);
    EXPECT_EQ(g.faceCount(), 32u);
    EXPECT_EQ(g.edgeCount(), 48u);
    std::size_t degree = g.incidentEdges(VertexId{5}).size();
    g.removeVertex(VertexId{5});
    EXPECT_EQ(g.edgeCount(), 48u - degree);
    EXPECT_EQ(g.faceCount(), 32u - 6u);
    for (FaceId f : g.faces()) {
        for (VertexId v : g.faceVertices(f))
            EXPECT_NE(v.value(), 5u);
    }
}

TEST(Graph, FacesFromRotationSystem) {
    // A square with a diagonal, plane rotation: neighbours counter-clockwise by angle.
    Graph g = square();
    g.addEdge(VertexId{0}, VertexId{1});
    g.addEdge(VertexId{1}, VertexId{2});
    g.addEdge(VertexId{2}, VertexId{3});
    g.addEdge(VertexId{3}, VertexId{0});
    g.addEdge(VertexId{0}, VertexId{2});
    g.setRotation(VertexId{0}, std::vector<VertexId>{VertexId{1}, VertexId{2}, VertexId{3}});
    g.setRotation(VertexId{1}, std::vector<VertexId>{VertexId{2}, VertexId{0}});
    g.setRotation(VertexId{2}, std::vector<VertexId>{VertexId{3}, VertexId{0}, VertexId{1}});
    g.setRotation(VertexId{3}, std::vector<VertexId>{VertexId{0}, VertexId{2}});
    auto faces = g.addFacesFromRotation();
    // Two inner triangles and the outer quadrilateral.
    ASSERT_EQ(faces.size(), 3u);
    EXPECT_TRUE(g.leftFace(VertexId{0}, VertexId{1}).has_value());
    auto inner = g.faceVertices(*g.leftFace(VertexId{0}, VertexId{1}));
    ASSERT_EQ(inner.size(), 3u);
    EXPECT_EQ(inner[0].value(), 0u);
    EXPECT_EQ(inner[1].value(), 1u);
    EXPECT_EQ(inner[2].value(), 2u);
    auto outer = g.faceVertices(*g.leftFace(VertexId{1}, VertexId{0}));
    EXPECT_EQ(outer.size(), 4u);
    // Every directed edge has a face now; a second call adds nothing.
    EXPECT_TRUE(g.addFacesFromRotation().empty());
    EXPECT_THROW(g.setRotation(VertexId{1}, std::vector<VertexId>{VertexId{3}, VertexId{0}}),
                 Exception);
}

TEST(Graph, Attributes) {
    Graph g = square();
    FaceId f = g.addFace({VertexId{0}, VertexId{1}, VertexId{2}});
    EXPECT_FALSE(g.color(VertexId{0}).has_value());
    g.setColor(VertexId{0}, Color{1, 0, 0, 1});
    EXPECT_EQ(g.color(VertexId{0})->toRgba8(), 0xff0000ffu);
    g.setColor(f, Color::fromRgba8(0x11223344));
    EXPECT_EQ(g.color(f)->toRgba8(), 0x11223344u);
    g.setSize(EdgeId{0}, 3.5f);
    EXPECT_EQ(g.size(EdgeId{0}), 3.5f);
    EXPECT_THROW(g.setSize(VertexId{0}, -1.0f), Exception);
    g.setVisible(f, false);
    g.setMasked(EdgeId{1}, true);
    EXPECT_FALSE(g.isVisible(f));
    EXPECT_TRUE(g.isMasked(EdgeId{1}));
    g.setLabel(VertexId{2}, "apex");
    EXPECT_EQ(g.label(VertexId{2}), "apex");
    g.setLabel(VertexId{2}, "");
    EXPECT_EQ(g.label(VertexId{2}), "");
    EXPECT_THROW(g.setColor(VertexId{77}, Color{}), Exception);
}

TEST(Graph, ExactPositions) {
    Graph g;
    ExactPoint3 p{Rational(1, 3), Rational(-2), Rational::parse("22/7").value()};
    VertexId v = g.addVertex(p);
    EXPECT_TRUE(g.hasExactPosition(v));
    EXPECT_EQ(g.exactPosition(v), p);
    EXPECT_DOUBLE_EQ(g.position(v).x, 1.0 / 3.0);
    g.setPosition(v, Vec3{1, 2, 3});
    EXPECT_FALSE(g.hasExactPosition(v));
}

TEST(Graph, SetPositionsMovesEveryLiveVertex) {
    Graph g = test::makeTorus(5, 6);
    g.setPosition(VertexId{2}, ExactPoint3{Rational(1, 3), Rational(0), Rational(1)});
    g.removeVertex(VertexId{4});
    std::vector<double> xyz(3 * std::size_t(g.vertexIdBound()));
    for (std::size_t i = 0; i < xyz.size(); ++i)
        xyz[i] = 0.5 * double(i);
    xyz[3 * 4] = std::nan("");  // a removed vertex's values are ignored
    g.setPositions(xyz);
    for (VertexId v : g.vertices()) {
        const double x = 1.5 * double(v.value());
        EXPECT_EQ(g.position(v), (Vec3{x, x + 0.5, x + 1.0})) << v.value();
    }
    EXPECT_FALSE(g.contains(VertexId{4}));
    EXPECT_FALSE(g.hasExactPosition(VertexId{2}));  // a double position replaces exact ones
    EXPECT_EQ(g.vertexCount(), 29u);
}

TEST(Graph, SetPositionsRejectsBadInputAndKeepsTheGraph) {
    Graph g = test::makeTorus(5, 6);
    const Graph before = g;
    std::vector<double> xyz(3 * std::size_t(g.vertexIdBound()), 1.0);
    auto shortList = g.trySetPositions(std::span<const double>(xyz).first(xyz.size() - 3));
    ASSERT_FALSE(shortList.ok());
    EXPECT_EQ(shortList.error().code, ErrorCode::InvalidArgument);
    xyz[3 * 17 + 2] = std::numeric_limits<double>::infinity();
    auto notFinite = g.trySetPositions(xyz);
    ASSERT_FALSE(notFinite.ok());
    EXPECT_EQ(notFinite.error().code, ErrorCode::NotFinite);
    EXPECT_NE(notFinite.error().message.find("vertex 17"), std::string::npos)
        << notFinite.error().message;
    EXPECT_THROW(g.setPositions(xyz), Exception);
    EXPECT_TRUE(g.sameContentAs(before));  // nothing was half applied
}

TEST(Graph, CopiesAndMoves) {
    Graph g = test::makeTorus(5, 6);
    Graph copy = g;
    EXPECT_TRUE(copy.sameContentAs(g));
    copy.setPosition(VertexId{3}, Vec3{7, 7, 7});
    EXPECT_FALSE(copy.sameContentAs(g));
    Graph moved = std::move(copy);
    EXPECT_EQ(moved.position(VertexId{3}), (Vec3{7, 7, 7}));
    EXPECT_EQ(copy.vertexCount(), 0u);  // NOLINT(bugprone-use-after-move): documented empty
}

// Every mutation that can fail has a plain form that throws and a try form that returns
// the same error; both leave the graph unchanged (the API's one error policy).
TEST(Graph, EveryFallibleMutationHasATryFormThatKeepsTheGraph) {
    Graph g;
    const VertexId a = g.addVertex(Vec3{0, 0, 0});
    const VertexId b = g.addVertex(Vec3{1, 0, 0});
    const VertexId c = g.addVertex(Vec3{0, 1, 0});
    g.addFace({a, b, c});
    const VertexId noVertex{40};
    const EdgeId noEdge{41};
    const FaceId noFace{42};
    const std::vector<VertexId> cycle{a, b, noVertex};
    const std::vector<VertexId> wrongNeighbours{noVertex};
    struct Case {
        const char* call;
        std::function<void(Graph&)> plain;
        std::function<Result<void>(Graph&)> tried;
        ErrorCode code;
    };
    const std::vector<Case> cases = {
        {"insertVertex (taken id)", [&](Graph& h) { h.insertVertex(a, Vec3{}); },
         [&](Graph& h) { return h.tryInsertVertex(a, Vec3{}); }, ErrorCode::DuplicateId},
        {"insertVertex (exact, NaN-free but taken)",
         [&](Graph& h) { h.insertVertex(b, ExactPoint3{}); },
         [&](Graph& h) { return h.tryInsertVertex(b, ExactPoint3{}); }, ErrorCode::DuplicateId},
        {"removeVertex", [&](Graph& h) { h.removeVertex(noVertex); },
         [&](Graph& h) { return h.tryRemoveVertex(noVertex); }, ErrorCode::UnknownId},
        {"insertEdge", [&](Graph& h) { h.insertEdge(EdgeId{9}, a, noVertex); },
         [&](Graph& h) { return h.tryInsertEdge(EdgeId{9}, a, noVertex); }, ErrorCode::UnknownId},
        {"removeEdge", [&](Graph& h) { h.removeEdge(noEdge); },
         [&](Graph& h) { return h.tryRemoveEdge(noEdge); }, ErrorCode::UnknownId},
        {"setRotation", [&](Graph& h) { h.setRotation(a, wrongNeighbours); },
         [&](Graph& h) { return h.trySetRotation(a, wrongNeighbours); },
         ErrorCode::InvalidArgument},
        {"insertFace", [&](Graph& h) { h.insertFace(FaceId{7}, cycle); },
         [&](Graph& h) { return h.tryInsertFace(FaceId{7}, cycle); }, ErrorCode::UnknownId},
        {"removeFace", [&](Graph& h) { h.removeFace(noFace); },
         [&](Graph& h) { return h.tryRemoveFace(noFace); }, ErrorCode::UnknownId},
        {"setColor", [&](Graph& h) { h.setColor(noEdge, Color{}); },
         [&](Graph& h) { return h.trySetColor(noEdge, Color{}); }, ErrorCode::UnknownId},
        {"setSize (negative)", [&](Graph& h) { h.setSize(a, -1.0f); },
         [&](Graph& h) { return h.trySetSize(a, -1.0f); }, ErrorCode::InvalidArgument},
        {"setVisible", [&](Graph& h) { h.setVisible(noFace, false); },
         [&](Graph& h) { return h.trySetVisible(noFace, false); }, ErrorCode::UnknownId},
        {"setMasked", [&](Graph& h) { h.setMasked(noVertex, true); },
         [&](Graph& h) { return h.trySetMasked(noVertex, true); }, ErrorCode::UnknownId},
        {"setLabel", [&](Graph& h) { h.setLabel(noFace, "x"); },
         [&](Graph& h) { return h.trySetLabel(noFace, "x"); }, ErrorCode::UnknownId},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.call);
        Graph plain = g;
        try {
            c.plain(plain);
            ADD_FAILURE() << "the plain call did not throw";
        } catch (const Exception& e) {
            EXPECT_EQ(e.error().code, c.code) << e.error().describe();
        }
        EXPECT_TRUE(plain.sameContentAs(g));
        Graph tried = g;
        Result<void> r = c.tried(tried);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, c.code) << r.error().describe();
        EXPECT_TRUE(tried.sameContentAs(g));
    }
    // And on success the try form does what the plain form does.
    Graph tried = g;
    ASSERT_TRUE(tried.trySetLabel(a, "a").ok());
    ASSERT_TRUE(tried.tryRemoveFace(FaceId{0}).ok());
    g.setLabel(a, "a");
    g.removeFace(FaceId{0});
    EXPECT_TRUE(tried.sameContentAs(g));
}

}  // namespace
}  // namespace nb
