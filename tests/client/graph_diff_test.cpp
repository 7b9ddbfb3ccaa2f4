// Change tracking and diffs: what an update puts on the wire, applied by a viewer-side
// decoder with the protocol's rules, must reproduce the client's graph.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "graph_encoder.h"
#include "nb/testing.h"
#include "nubuck/v1/envelope.pb.h"
#include "session_state.h"
#include "test_meshes.h"

namespace nb {
namespace {

namespace pb = nubuck::v1;

// Sends each update through a MeshUpdateEncoder and applies the frames to `viewer`.
class DiffTest : public ::testing::Test {
protected:
    std::vector<std::string> send(Graph& g) {
        auto frames = encoder.update(g);
        EXPECT_TRUE(frames.ok()) << frames.error().describe();
        if (!frames.ok())
            return {};
        auto applied = test::applyFrames(viewer, frames.value());
        EXPECT_TRUE(applied.ok()) << applied.error().describe();
        return frames.value();
    }
    static pb::GraphDiff diffOf(const std::string& frame) {
        pb::Envelope e;
        EXPECT_TRUE(e.ParseFromString(frame));
        return e.graph_diff();
    }

    testing::MeshUpdateEncoder encoder{MeshId{3}, 5};
    Graph viewer;
};

TEST_F(DiffTest, FirstUpdateSendsEverythingWithImplicitEdges) {
    Graph g = test::makeTorus(6, 8);
    auto frames = send(g);
    ASSERT_EQ(frames.size(), 1u);
    pb::GraphDiff d = diffOf(frames[0]);
    EXPECT_TRUE(d.reset());
    EXPECT_EQ(d.mesh(), 3u);
    EXPECT_EQ(d.added_vertices().positions_size(), 48 * 3);
    EXPECT_EQ(d.added_edges().endpoints_size(), 0);  // all implied by the faces
    EXPECT_EQ(d.added_faces().uniform_size(), 3u);
    EXPECT_TRUE(viewer.sameContentAs(g));
}

TEST_F(DiffTest, UnchangedGraphSendsNothing) {
    Graph g = test::makeTorus(6, 8);
    send(g);
    EXPECT_TRUE(send(g).empty());
    Graph copy = g;  // a different object, same content: compared, still nothing
    EXPECT_TRUE(send(copy).empty());
}

TEST_F(DiffTest, MoveSendsOnlyTheMove) {
    Graph g = test::makeTorus(6, 8);
    send(g);
    g.setPosition(VertexId{7}, Vec3{9, 8, 7});
    auto frames = send(g);
    ASSERT_EQ(frames.size(), 1u);
    pb::GraphDiff d = diffOf(frames[0]);
    EXPECT_FALSE(d.reset());
    ASSERT_EQ(d.moved_vertices().ids_size(), 1);
    EXPECT_EQ(d.moved_vertices().ids(0), 7u);
    EXPECT_EQ(d.added_vertices().positions_size(), 0);
    EXPECT_EQ(d.added_faces().vertex_ids_size(), 0);
    EXPECT_TRUE(viewer.sameContentAs(g));
}

TEST_F(DiffTest, SetPositionsSendsEveryLiveVertexAsMoved) {
    Graph g = test::makeTorus(6, 8);
    g.removeVertex(VertexId{5});
    send(g);
    std::vector<double> xyz(3 * std::size_t(g.vertexIdBound()));
    for (std::size_t i = 0; i < xyz.size(); ++i)
        xyz[i] = std::sin(double(i));
    g.setPositions(xyz);
    auto frames = send(g);
    ASSERT_EQ(frames.size(), 1u);
    pb::GraphDiff d = diffOf(frames[0]);
    EXPECT_FALSE(d.reset());
    // The testing encoder writes what any 1.x viewer takes: listed ids (no dense block).
    EXPECT_EQ(d.moved_vertices().ids_size(), 47);
    EXPECT_EQ(d.added_faces().vertex_ids_size(), 0);
    EXPECT_TRUE(viewer.sameContentAs(g));
}

TEST(DenseMoves, ContiguousMovesGoWithoutIdsToNewViewers) {
    Graph g = test::makeTorus(6, 8);
    detail::MeshRecord record;
    ASSERT_TRUE(detail::prepareMeshUpdate(record, 3, g, detail::kMaxFrameBytes).ok());
    Graph viewer = g;
    std::vector<double> xyz(3 * std::size_t(g.vertexIdBound()));
    for (std::size_t i = 0; i < xyz.size(); ++i)
        xyz[i] = std::cos(double(i));
    g.setPositions(xyz);
    auto dense = detail::beginMeshUpdate(record, 3, g, detail::kMaxFrameBytes, true);
    ASSERT_TRUE(dense.ok()) << dense.error().describe();
    ASSERT_EQ(dense.value().chunks.size(), 1u);
    EXPECT_FALSE(dense.value().mirrorCopyPending);
    pb::Envelope e;
    ASSERT_TRUE(e.ParseFromString(dense.value().chunks[0]));
    const pb::VertexMoves& mv = e.graph_diff().moved_vertices();
    EXPECT_EQ(mv.ids_size(), 0);
    EXPECT_EQ(mv.first_id(), 0u);
    EXPECT_EQ(mv.positions_size(), 48 * 3);
    ASSERT_TRUE(test::applyFrames(viewer, dense.value().chunks).ok());
    EXPECT_TRUE(viewer.sameContentAs(g));

    // A run with a hole is not dense: its ids are listed.
    g.removeVertex(VertexId{20});
    ASSERT_TRUE(detail::prepareMeshUpdate(record, 3, g, detail::kMaxFrameBytes).ok());
    g.setPositions(xyz);
    auto holed = detail::beginMeshUpdate(record, 3, g, detail::kMaxFrameBytes, true);
    ASSERT_TRUE(holed.ok());
    ASSERT_TRUE(e.ParseFromString(holed.value().chunks.at(0)));
    EXPECT_EQ(e.graph_diff().moved_vertices().ids_size(), 47);
}

TEST_F(DiffTest, AddRecolorDelete) {
    Graph g = test::makeTorus(6, 8);
    send(g);
    // add: a new vertex with a fan of two faces on the outside of the torus surface
    VertexId apex = g.addVertex(Vec3{0, 0, 5});
    g.removeFace(FaceId{0});
    g.addFace({VertexId{0}, VertexId{8}, apex});
    g.addFace({apex, VertexId{8}, VertexId{9}});
    g.addEdge(apex, VertexId{20});  // an edge no face implies
    auto frames = send(g);
    ASSERT_EQ(frames.size(), 1u);
    pb::GraphDiff d = diffOf(frames[0]);
    EXPECT_EQ(d.removed_faces_size(), 1);
    EXPECT_EQ(d.added_vertices().positions_size(), 3);
    EXPECT_EQ(d.added_faces().vertex_ids_size(), 6);
    EXPECT_TRUE(viewer.sameContentAs(g));

    // recolor and other attributes
    g.setColor(VertexId{3}, Color{0, 1, 0, 1});
    g.setColor(FaceId{5}, Color{0, 0, 1, 0.5f});
    g.setSize(VertexId{4}, 2.0f);
    g.setLabel(EdgeId{2}, "e2");
    g.setVisible(FaceId{6}, false);
    g.setMasked(EdgeId{3}, true);
    frames = send(g);
    ASSERT_EQ(frames.size(), 1u);
    d = diffOf(frames[0]);
    EXPECT_EQ(d.colors_size(), 2);
    EXPECT_EQ(d.sizes_size(), 1);
    EXPECT_EQ(d.labels_size(), 1);
    EXPECT_EQ(d.moved_vertices().ids_size(), 0);
    EXPECT_TRUE(viewer.sameContentAs(g));

    // delete
    g.removeVertex(VertexId{10});
    g.removeEdge(EdgeId{1});
    frames = send(g);
    ASSERT_EQ(frames.size(), 1u);
    d = diffOf(frames[0]);
    EXPECT_EQ(d.removed_vertices_size(), 1);
    EXPECT_GE(d.removed_edges_size(), 1);
    EXPECT_TRUE(viewer.sameContentAs(g));
}

TEST_F(DiffTest, AddThenRemoveBeforeSendingSendsNothing) {
    Graph g = test::makeTorus(4, 4);
    send(g);
    VertexId v = g.addVertex(Vec3{1, 1, 1});
    g.setColor(v, Color{});
    g.removeVertex(v);
    EXPECT_TRUE(send(g).empty());
    EXPECT_EQ(g.pendingChangeCount(), 0u);
}

TEST_F(DiffTest, ReplacedElementWithTheSameId) {
    Graph g = test::makeTorus(4, 4);
    send(g);
    g.removeVertex(VertexId{2});
    g.insertVertex(VertexId{2}, Vec3{3, 3, 3});
    auto frames = send(g);
    pb::GraphDiff d = diffOf(frames.at(0));
    EXPECT_EQ(d.removed_vertices_size(), 1);
    EXPECT_EQ(d.added_vertices().positions_size(), 3);
    EXPECT_TRUE(viewer.sameContentAs(g));
}

TEST_F(DiffTest, EdgesThatCannotBeImplicitGoExplicitly) {
    // An edge created before the face that uses it, with the opposite orientation and an
    // id out of the face's implicit sequence: the encoder must list it in added_edges.
    Graph g;
    for (int i = 0; i < 4; ++i)
        g.addVertex(Vec3{double(i), double(i * i), 0});
    g.addEdge(VertexId{1}, VertexId{0});
    g.addFace({VertexId{0}, VertexId{1}, VertexId{2}});
    g.addEdge(VertexId{3}, VertexId{0});
    g.addFace({VertexId{0}, VertexId{2}, VertexId{3}});
    send(g);
    EXPECT_TRUE(viewer.sameContentAs(g));
    for (EdgeId e : g.edges()) {
        EXPECT_EQ(viewer.endpoints(e), g.endpoints(e)) << e.value();
    }
}

TEST_F(DiffTest, FreshGraphObjectIsComparedNotReset) {
    Graph g = test::makeTorus(8, 8);
    send(g);
    // An adapter builds a new graph each time; only the difference goes out.
    Graph next = test::makeTorus(8, 8);
    next.setPosition(VertexId{11}, Vec3{0, 0, 0});
    auto frames = send(next);
    ASSERT_EQ(frames.size(), 1u);
    pb::GraphDiff d = diffOf(frames[0]);
    EXPECT_FALSE(d.reset());
    EXPECT_EQ(d.moved_vertices().ids_size(), 1);
    EXPECT_TRUE(viewer.sameContentAs(next));
}

TEST_F(DiffTest, ClearResets) {
    Graph g = test::makeTorus(4, 4);
    send(g);
    g.clear();
    g.addVertex(Vec3{1, 2, 3});
    auto frames = send(g);
    EXPECT_TRUE(diffOf(frames.at(0)).reset());
    EXPECT_TRUE(viewer.sameContentAs(g));
}

TEST_F(DiffTest, LargeUpdatesAreChunked) {
    Graph g = test::makeTorus(300, 300);  // 90k vertices, 180k faces: a few MiB
    auto frames = send(g);
    ASSERT_GT(frames.size(), 1u);
    std::uint32_t update = diffOf(frames[0]).update();
    for (std::size_t i = 0; i < frames.size(); ++i) {
        pb::GraphDiff d = diffOf(frames[i]);
        EXPECT_EQ(d.update(), update);
        EXPECT_EQ(d.more_follows(), i + 1 < frames.size());
        EXPECT_EQ(d.reset(), i == 0);
        EXPECT_LE(frames[i].size(), (4u << 20) + 4096);
    }
    EXPECT_TRUE(viewer.sameContentAs(g));
}

TEST_F(DiffTest, ExactCoordinatesSurviveTheWire) {
    Graph g;
    std::vector<ExactPoint3> points = {
        {Rational(1, 3), Rational(-2, 7),
         Rational::parse("123456789012345678901234567890/7").value()},
        {Rational(0), Rational(1), Rational(-1, 1000000007)},
        {Rational(5, 2), Rational(7, 3), Rational(11, 13)},
    };
    for (const auto& p : points)
        g.addVertex(p);
    g.addVertex(Vec3{0.1, 0.2, 0.3});  // a double-only vertex next to exact ones
    g.addFace({VertexId{0}, VertexId{1}, VertexId{2}});
    send(g);
    for (std::uint32_t i = 0; i < points.size(); ++i) {
        ASSERT_TRUE(viewer.hasExactPosition(VertexId{i}));
        EXPECT_EQ(viewer.exactPosition(VertexId{i})->x.text(), points[i].x.text());
        EXPECT_EQ(viewer.exactPosition(VertexId{i}), points[i]);
    }
    EXPECT_FALSE(viewer.hasExactPosition(VertexId{3}));
    EXPECT_EQ(viewer.position(VertexId{3}), (Vec3{0.1, 0.2, 0.3}));
    // An exact move, then a move back to doubles.
    ExactPoint3 moved{Rational(22, 7), Rational(355, 113), Rational(-1, 3)};
    g.setPosition(VertexId{1}, moved);
    send(g);
    EXPECT_EQ(viewer.exactPosition(VertexId{1}), moved);
    g.setPosition(VertexId{1}, Vec3{1, 1, 1});
    send(g);
    EXPECT_FALSE(viewer.hasExactPosition(VertexId{1}));
    EXPECT_TRUE(viewer.sameContentAs(g));
}

TEST_F(DiffTest, NonFiniteNeverReachesTheWire) {
    Graph g = test::makeTorus(4, 4);
    send(g);
    EXPECT_FALSE(g.trySetPosition(VertexId{0}, Vec3{std::nan(""), 0, 0}).ok());
    EXPECT_TRUE(send(g).empty());
}

}  // namespace
}  // namespace nb
