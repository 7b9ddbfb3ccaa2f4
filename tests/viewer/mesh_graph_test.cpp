// Direct tests of the world's graphs: every diff kind, cascades, atomicity, validation
// field paths, change tracking.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "diff_builder.h"
#include "viewer/world/world.h"

namespace nb::viewer {
namespace {

using test::DiffBuilder;
using test::tetrahedronDiff;

constexpr ClientInstance kClient{42};
constexpr MeshKey kMesh{kClient, 1};

class MeshGraphTest : public ::testing::Test {
protected:
    void SetUp() override {
        world.clientConnected(kClient, "test");
        ASSERT_FALSE(world.createMesh(kMesh, {}));
    }
    const MeshGraph& graph() const { return world.mesh(kMesh)->graph(); }
    CommandResult apply(const DiffBuilder& d) { return world.applyGraphDiff(kMesh, d.view()); }
    std::vector<std::uint32_t> cycleIds(std::uint32_t face) const {
        std::vector<Slot> cycle;
        graph().faceCycle(graph().faceSlot(FaceId{face}), cycle);
        std::vector<std::uint32_t> ids;
        for (Slot s : cycle)
            ids.push_back(graph().vertexIds()[s]);
        return ids;
    }
    std::pair<std::uint32_t, std::uint32_t> endpointIds(std::uint32_t edge) const {
        const Slot s = graph().edgeSlot(EdgeId{edge});
        return {graph().vertexIds()[graph().edgeEndpoints()[2 * s]],
                graph().vertexIds()[graph().edgeEndpoints()[2 * s + 1]]};
    }
    World world;
};

TEST_F(MeshGraphTest, ClosedTriangleMeshGetsImplicitEdgesInCycleOrder) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    EXPECT_EQ(graph().vertexCount(), 4u);
    EXPECT_EQ(graph().faceCount(), 4u);
    ASSERT_EQ(graph().edgeCount(), 6u);
    // Face 0 = (0 2 1) implies 100 = {0,2}, 101 = {2,1}, 102 = {1,0}; face 1 = (0 1 3)
    // implies 103 = {1,3}, 104 = {3,0}; face 2 = (0 3 2) implies 105 = {3,2}.
    EXPECT_EQ(endpointIds(100), std::make_pair(0u, 2u));
    EXPECT_EQ(endpointIds(101), std::make_pair(2u, 1u));
    EXPECT_EQ(endpointIds(102), std::make_pair(1u, 0u));
    EXPECT_EQ(endpointIds(103), std::make_pair(1u, 3u));
    EXPECT_EQ(endpointIds(104), std::make_pair(3u, 0u));
    EXPECT_EQ(endpointIds(105), std::make_pair(3u, 2u));
    EXPECT_EQ(cycleIds(3), (std::vector<std::uint32_t>{1, 2, 3}));
    EXPECT_EQ(graph().liveTriangleCount(), 4u);
}

TEST_F(MeshGraphTest, DenseIdsThenScatteredIdsStayFindable) {
    // Ids 10..13 follow their slots; 7, 1000 and a reused slot with a new id do not.
    DiffBuilder dense;
    for (std::uint32_t i = 0; i < 4; ++i)
        dense.vertex(10 + i, i, 0, 0);
    ASSERT_FALSE(apply(dense));
    EXPECT_EQ(graph().vertexSlot(VertexId{12}), 2u);
    EXPECT_EQ(graph().vertexSlot(VertexId{9}), kNoSlot);
    EXPECT_EQ(graph().vertexSlot(VertexId{14}), kNoSlot);

    DiffBuilder scattered;
    scattered.removedVertices = {11};
    scattered.vertex(7, 0, 1, 0);     // reuses slot 1 under another id
    scattered.vertex(1000, 0, 2, 0);  // a new slot far from its id
    ASSERT_FALSE(apply(scattered));
    for (std::uint32_t id : {10u, 12u, 13u, 7u, 1000u}) {
        const Slot s = graph().vertexSlot(VertexId{id});
        ASSERT_NE(s, kNoSlot) << id;
        EXPECT_EQ(graph().vertexIds()[s], id);
    }
    EXPECT_EQ(graph().vertexSlot(VertexId{11}), kNoSlot);
    EXPECT_EQ(graph().vertexCount(), 5u);

    // Duplicate checks still see every id.
    DiffBuilder again;
    again.vertex(1000, 0, 0, 0);
    ASSERT_TRUE(apply(again));
}

TEST_F(MeshGraphTest, RemovedIdsThatComeBackGetTheirSlotsBack) {
    // A live generator shrinks and grows the same dense ids: they keep their own slots.
    DiffBuilder all;
    for (std::uint32_t i = 0; i < 100; ++i)
        all.vertex(i, i, 0, 0);
    ASSERT_FALSE(apply(all));
    for (int round = 0; round < 3; ++round) {
        DiffBuilder shrink;
        for (std::uint32_t i = 50; i < 100; ++i)
            shrink.removedVertices.push_back(i);
        ASSERT_FALSE(apply(shrink));
        DiffBuilder grow;
        for (std::uint32_t i = 50; i < 100; ++i)
            grow.vertex(i, i, 1, 0);
        ASSERT_FALSE(apply(grow));
    }
    EXPECT_EQ(graph().vertexSlotCount(), 100u);
    for (std::uint32_t id = 0; id < 100; ++id)
        ASSERT_EQ(graph().vertexSlot(VertexId{id}), id);

    // Ids out of the pattern take the free slots, and every id stays findable.
    DiffBuilder other;
    for (std::uint32_t i = 20; i < 30; ++i) {
        other.removedVertices.push_back(i);
        other.vertex(200 + i, i, 2, 0);
    }
    ASSERT_FALSE(apply(other));
    EXPECT_EQ(graph().vertexSlotCount(), 100u);
    for (std::uint32_t id = 0; id < 100; ++id) {
        const std::uint32_t shown = id >= 20 && id < 30 ? 200 + id : id;
        const Slot s = graph().vertexSlot(VertexId{shown});
        ASSERT_NE(s, kNoSlot) << shown;
        EXPECT_EQ(graph().vertexIds()[s], shown);
        EXPECT_EQ(graph().vertexSlot(VertexId{id >= 20 && id < 30 ? id : 200 + id}), kNoSlot);
    }
}

TEST_F(MeshGraphTest, GraphInChunksEqualsGraphInOneDiff) {
    // A strip of triangles sent in several diffs (later chunks reuse earlier vertices
    // and edges) ends up exactly like the same strip sent at once.
    auto strip = [](std::uint32_t firstFace, std::uint32_t faces, bool vertices) {
        DiffBuilder d;
        if (vertices) {
            for (std::uint32_t i = 0; i < 2002; ++i)
                d.vertex(i, i / 2, i % 2, 0);
        }
        for (std::uint32_t f = firstFace; f < firstFace + faces; ++f) {
            d.face(f, f % 2 == 0 ? std::initializer_list<std::uint32_t>{f, f + 1, f + 2}
                                 : std::initializer_list<std::uint32_t>{f + 1, f, f + 2});
        }
        d.firstImplicitEdgeId = 100000 + firstFace * 2;
        return d;
    };
    DiffBuilder whole = strip(0, 2000, true);
    ASSERT_FALSE(apply(whole));
    const std::uint64_t wholeHash = world.hash();
    const std::size_t wholeEdges = graph().edgeCount();

    World chunked;
    chunked.clientConnected(kClient, "test");
    ASSERT_FALSE(chunked.createMesh(kMesh, {}));
    DiffBuilder vertices = strip(0, 0, true);
    ASSERT_FALSE(chunked.applyGraphDiff(kMesh, vertices.view()));
    // Implicit edge ids of each chunk: the edges that chunk creates, numbered on.
    std::uint32_t nextEdgeId = 100000;
    for (std::uint32_t first = 0; first < 2000; first += 300) {
        DiffBuilder d = strip(first, std::min<std::uint32_t>(300, 2000 - first), false);
        d.firstImplicitEdgeId = nextEdgeId;
        const std::size_t edgesBefore = chunked.mesh(kMesh)->graph().edgeCount();
        ASSERT_FALSE(chunked.applyGraphDiff(kMesh, d.view())) << first;
        nextEdgeId += std::uint32_t(chunked.mesh(kMesh)->graph().edgeCount() - edgesBefore);
    }
    const MeshGraph& g = chunked.mesh(kMesh)->graph();
    EXPECT_EQ(g.faceCount(), 2000u);
    EXPECT_EQ(g.edgeCount(), wholeEdges);
    EXPECT_EQ(g.liveTriangleCount(), 2000u);
    // Every edge of every face is found between its vertex slots.
    std::vector<Slot> cycle;
    for (Slot f = 0; f < g.faceSlotCount(); ++f) {
        g.faceCycle(f, cycle);
        for (std::size_t k = 0; k < cycle.size(); ++k)
            EXPECT_NE(g.edgeBetween(cycle[k], cycle[(k + 1) % cycle.size()]), kNoSlot);
    }
    // The same implicit edge ids in the same order: the two worlds hash alike.
    EXPECT_EQ(chunked.hash(), wholeHash);
}

TEST_F(MeshGraphTest, PolygonFacesAreFanTriangulated) {
    DiffBuilder d;
    for (std::uint32_t i = 0; i < 5; ++i)
        d.vertex(i, std::cos(i), std::sin(i), 0);
    d.face(7, {0, 1, 2, 3, 4});
    ASSERT_FALSE(apply(d));
    const Slot f = graph().faceSlot(FaceId{7});
    ASSERT_EQ(graph().faceTriangleCount()[f], 3u);
    const std::uint32_t first = graph().faceFirstTriangle()[f];
    const auto tris = graph().triangles();
    const auto ids = graph().vertexIds();
    std::vector<std::uint32_t> corners;
    for (std::uint32_t t = first; t < first + 3; ++t) {
        for (int k = 0; k < 3; ++k)
            corners.push_back(ids[tris[3 * t + k]]);
        EXPECT_EQ(graph().triangleFaces()[t], f);
    }
    EXPECT_EQ(corners, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
    EXPECT_EQ(cycleIds(7), (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
    EXPECT_EQ(graph().edgeCount(), 5u);
}

TEST_F(MeshGraphTest, ExplicitEdgesAreNotDuplicatedByFaces) {
    DiffBuilder d;
    d.vertex(0, 0, 0, 0);
    d.vertex(1, 1, 0, 0);
    d.vertex(2, 0, 1, 0);
    d.edge(50, 0, 1);
    d.face(0, {0, 1, 2});
    d.firstImplicitEdgeId = 60;
    ASSERT_FALSE(apply(d));
    EXPECT_EQ(graph().edgeCount(), 3u);
    EXPECT_NE(graph().edgeSlot(EdgeId{50}), kNoSlot);
    EXPECT_NE(graph().edgeSlot(EdgeId{60}), kNoSlot);  // {1,2}
    EXPECT_NE(graph().edgeSlot(EdgeId{61}), kNoSlot);  // {2,0}
    EXPECT_EQ(graph().edgeSlot(EdgeId{62}), kNoSlot);
}

TEST_F(MeshGraphTest, RemovingAnEdgeRemovesItsFaces) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    DiffBuilder d;
    d.removedEdges = {100};  // {0,2}: used by faces 0 and 2
    ASSERT_FALSE(apply(d));
    EXPECT_EQ(graph().edgeCount(), 5u);
    EXPECT_EQ(graph().faceCount(), 2u);
    EXPECT_EQ(graph().faceSlot(FaceId{0}), kNoSlot);
    EXPECT_EQ(graph().faceSlot(FaceId{2}), kNoSlot);
    EXPECT_NE(graph().faceSlot(FaceId{1}), kNoSlot);
    EXPECT_EQ(graph().liveTriangleCount(), 2u);
}

TEST_F(MeshGraphTest, RemovingAVertexRemovesIncidentEdgesAndFaces) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    DiffBuilder d;
    d.removedVertices = {3};
    ASSERT_FALSE(apply(d));
    EXPECT_EQ(graph().vertexCount(), 3u);
    EXPECT_EQ(graph().edgeCount(), 3u);
    EXPECT_EQ(graph().faceCount(), 1u);
    EXPECT_NE(graph().faceSlot(FaceId{0}), kNoSlot);
}

TEST_F(MeshGraphTest, RemovedIdsCanBeReusedInTheSameDiff) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    DiffBuilder d;
    d.removedVertices = {3};
    d.vertex(3, 5, 5, 5);
    d.face(1, {0, 1, 3});
    d.firstImplicitEdgeId = 103;  // ids of the edges removed with vertex 3 are free again
    ASSERT_FALSE(apply(d));
    EXPECT_EQ(graph().vertexCount(), 4u);
    EXPECT_EQ(graph().faceCount(), 2u);
    EXPECT_EQ(graph().edgeCount(), 5u);
    const Slot s = graph().vertexSlot(VertexId{3});
    EXPECT_EQ(graph().positions()[3 * s], 5.0);
}

TEST_F(MeshGraphTest, RemovingAFaceKeepsItsEdges) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    DiffBuilder d;
    d.removedFaces = {3};
    ASSERT_FALSE(apply(d));
    EXPECT_EQ(graph().faceCount(), 3u);
    EXPECT_EQ(graph().edgeCount(), 6u);
    // A new triangle reuses the dead triangle.
    const std::uint32_t triangles = graph().triangleCount();
    DiffBuilder again;
    again.face(9, {1, 2, 3});
    ASSERT_FALSE(apply(again));
    EXPECT_EQ(graph().triangleCount(), triangles);
}

TEST_F(MeshGraphTest, ResetClearsTheGraphFirst) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    DiffBuilder d = tetrahedronDiff();
    d.reset = true;
    ASSERT_FALSE(apply(d));  // the same ids again: valid because the old graph is gone
    EXPECT_EQ(graph().vertexCount(), 4u);
    EXPECT_EQ(graph().edgeCount(), 6u);
}

TEST_F(MeshGraphTest, MovesAndExactText) {
    DiffBuilder d;
    d.vertex(0, 0.5, 0, 0);
    d.exact = {"1/2", "0", "-7/3"};
    ASSERT_FALSE(apply(d));
    const Slot s = graph().vertexSlot(VertexId{0});
    EXPECT_EQ(graph().exact(s), "1/2\n0\n-7/3");
    DiffBuilder m;
    m.move(0, 1, 2, 3);
    m.moveExact = {"1", "2", "3"};
    ASSERT_FALSE(apply(m));
    EXPECT_EQ(graph().exact(s), "1\n2\n3");
    EXPECT_EQ(graph().positions()[3 * s + 2], 3.0);
    DiffBuilder inexact;
    inexact.move(0, 4, 4, 4);
    ASSERT_FALSE(apply(inexact));
    EXPECT_EQ(graph().exact(s), "");  // a double-only move invalidates the exact text
}

TEST_F(MeshGraphTest, ThreeEmptyExactTextsMeanNone) {
    DiffBuilder d;
    d.vertex(0, 0.5, 0, 0);
    d.vertex(1, 1, 1, 1);
    d.exact = {"1/2", "0", "0", "", "", ""};
    ASSERT_FALSE(apply(d));
    EXPECT_EQ(graph().exact(graph().vertexSlot(VertexId{0})), "1/2\n0\n0");
    EXPECT_EQ(graph().exact(graph().vertexSlot(VertexId{1})), "");
    DiffBuilder partial;
    partial.vertex(2, 0, 0, 0);
    partial.exact = {"1", "", "3"};
    const CommandResult r = apply(partial);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->field, "added_vertices.exact[1]");
}

TEST_F(MeshGraphTest, Attributes) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    DiffBuilder d;
    d.colors.push_back({ElementKind::Vertex, {1}, {0xFF0000FFu}});
    d.colors.push_back({ElementKind::Face, {2}, {0x00FF00FFu}});
    d.sizeAttrs.push_back({ElementKind::Edge, {101}, {3.5f}});
    d.flags.push_back({ElementKind::Vertex, ElementFlag::Visible, {}, {2}});
    d.flags.push_back({ElementKind::Edge, ElementFlag::Masked, {103}, {}});
    d.labels.push_back({ElementKind::Vertex, {0, 3}, {"origin", "apex"}});
    ASSERT_FALSE(apply(d));
    const MeshGraph& g = graph();
    const Slot v1 = g.vertexSlot(VertexId{1});
    EXPECT_TRUE(g.vertexStates()[v1] & kStateOwnColor);
    EXPECT_EQ(g.vertexColors()[v1], 0xFF0000FFu);
    EXPECT_FALSE(g.vertexStates()[g.vertexSlot(VertexId{0})] & kStateOwnColor);
    EXPECT_EQ(g.faceColors()[g.faceSlot(FaceId{2})], 0x00FF00FFu);
    EXPECT_EQ(g.edgeSizes()[g.edgeSlot(EdgeId{101})], 3.5f);
    EXPECT_FALSE(g.vertexStates()[g.vertexSlot(VertexId{2})] & kStateVisible);
    EXPECT_TRUE(g.edgeStates()[g.edgeSlot(EdgeId{103})] & kStateMasked);
    EXPECT_EQ(g.label(ElementKind::Vertex, g.vertexSlot(VertexId{3})), "apex");
    DiffBuilder clear;
    clear.labels.push_back({ElementKind::Vertex, {3}, {""}});
    ASSERT_FALSE(apply(clear));
    EXPECT_EQ(g.label(ElementKind::Vertex, g.vertexSlot(VertexId{3})), "");
}

// --- Validation: every failure names its field and leaves the world unchanged --------------

struct BadDiffCase {
    const char* name;
    void (*make)(DiffBuilder&);
    ErrorCode code;
    const char* field;
};

const BadDiffCase kBadDiffs[] = {
    {"unknown face vertex",
     [](DiffBuilder& d) {
         d.vertex(10, 0, 0, 0);
         d.vertex(11, 1, 0, 0);
         d.face(20, {10, 11, 12});
     },
     ErrorCode::UnknownId, "added_faces.vertex_ids[2]"},
    {"unknown vertex deep in a block",
     [](DiffBuilder& d) {
         d.face(20, {0, 1, 2});
         d.face(21, {0, 2, 99});
     },
     ErrorCode::UnknownId, "added_faces.vertex_ids[5]"},
    {"nan position", [](DiffBuilder& d) { d.vertex(10, 0, std::nan(""), 0); }, ErrorCode::NotFinite,
     "added_vertices.positions[1]"},
    {"infinite move", [](DiffBuilder& d) { d.move(1, 0, 0, HUGE_VAL); }, ErrorCode::NotFinite,
     "moved_vertices.positions[5]"},
    {"positions not triples",
     [](DiffBuilder& d) {
         d.positions = {1, 2, 3, 4};
     },
     ErrorCode::CountMismatch, "added_vertices.positions"},
    {"ids count",
     [](DiffBuilder& d) {
         d.vertex(10, 0, 0, 0);
         d.vertexIds.push_back(11);
     },
     ErrorCode::CountMismatch, "added_vertices.ids"},
    {"sizes exceed payload",
     [](DiffBuilder& d) {
         d.sizes = {3, 3};
         d.faceVertices = {0, 1, 2};
     },
     ErrorCode::CountMismatch, "added_faces.sizes"},
    {"face too small",
     [](DiffBuilder& d) {
         d.face(20, {0, 1});
     },
     ErrorCode::OutOfRange, "added_faces.sizes[0]"},
    {"consecutive repeat",
     [](DiffBuilder& d) {
         d.face(20, {0, 1, 1});
     },
     ErrorCode::OutOfRange, "added_faces.vertex_ids[2]"},
    {"wrap-around repeat",
     [](DiffBuilder& d) {
         d.face(20, {0, 1, 2, 0});
     },
     ErrorCode::OutOfRange, "added_faces.vertex_ids[0]"},
    {"duplicate vertex", [](DiffBuilder& d) { d.vertex(3, 0, 0, 0); }, ErrorCode::DuplicateId,
     "added_vertices.ids[0]"},
    {"vertex added twice",
     [](DiffBuilder& d) {
         d.vertex(10, 0, 0, 0);
         d.vertex(10, 1, 0, 0);
     },
     ErrorCode::DuplicateId, "added_vertices.ids[1]"},
    {"duplicate face",
     [](DiffBuilder& d) {
         d.face(2, {1, 3, 2});
     },
     ErrorCode::DuplicateId, "added_faces.ids[0]"},
    {"duplicate edge id",
     [](DiffBuilder& d) {
         d.vertex(10, 0, 0, 0);
         d.edge(100, 0, 10);
     },
     ErrorCode::DuplicateId, "added_edges.ids[0]"},
    {"parallel edge", [](DiffBuilder& d) { d.edge(200, 2, 0); }, ErrorCode::DuplicateId,
     "added_edges.endpoints[0]"},
    {"self loop", [](DiffBuilder& d) { d.edge(200, 1, 1); }, ErrorCode::OutOfRange,
     "added_edges.endpoints[1]"},
    {"implicit id collides",
     [](DiffBuilder& d) {
         d.vertex(10, 0, 0, 0);
         d.face(20, {0, 1, 10});
         d.firstImplicitEdgeId = 104;  // {1,10} would get 104, which exists
     },
     ErrorCode::DuplicateId, "added_faces.first_implicit_edge_id"},
    {"remove unknown", [](DiffBuilder& d) { d.removedVertices = {77}; }, ErrorCode::UnknownId,
     "removed_vertices[0]"},
    {"remove twice",
     [](DiffBuilder& d) {
         d.removedFaces = {1, 1};
     },
     ErrorCode::DuplicateId, "removed_faces[1]"},
    {"face uses removed vertex",
     [](DiffBuilder& d) {
         d.removedVertices = {3};
         d.face(20, {0, 1, 3});
     },
     ErrorCode::UnknownId, "added_faces.vertex_ids[2]"},
    {"colour of removed face",
     [](DiffBuilder& d) {
         d.removedEdges = {100};
         d.colors.push_back({ElementKind::Face, {1, 2}, {1, 2}});
     },
     ErrorCode::UnknownId, "colors[1].ids[1]"},
    {"colour count",
     [](DiffBuilder& d) {
         d.colors.push_back({ElementKind::Vertex, {0, 1}, {1}});
     },
     ErrorCode::CountMismatch, "colors[1].rgba"},
    {"negative size",
     [](DiffBuilder& d) {
         d.sizeAttrs.push_back({ElementKind::Vertex, {0}, {-1}});
     },
     ErrorCode::OutOfRange, "sizes[0].values[0]"},
    {"face size",
     [](DiffBuilder& d) {
         d.sizeAttrs.push_back({ElementKind::Face, {0}, {1}});
     },
     ErrorCode::OutOfRange, "sizes[0].kind"},
    {"flag unknown id",
     [](DiffBuilder& d) {
         d.flags.push_back({ElementKind::Edge, ElementFlag::Masked, {}, {999}});
     },
     ErrorCode::UnknownId, "flags[0].cleared_ids[0]"},
    {"label count",
     [](DiffBuilder& d) {
         d.labels.push_back({ElementKind::Vertex, {0}, {}});
     },
     ErrorCode::CountMismatch, "labels[0].labels"},
    {"bad rational",
     [](DiffBuilder& d) {
         d.vertex(10, 0, 0, 0);
         d.exact = {"1", "2/0", "3"};
     },
     ErrorCode::Malformed, "added_vertices.exact[1]"},
    {"exact count",
     [](DiffBuilder& d) {
         d.vertex(10, 0, 0, 0);
         d.exact = {"1"};
     },
     ErrorCode::CountMismatch, "added_vertices.exact"},
    {"moved twice",
     [](DiffBuilder& d) {
         d.move(0, 1, 1, 1);
         d.move(0, 2, 2, 2);
     },
     ErrorCode::DuplicateId, "moved_vertices.ids[1]"},
    {"move unknown", [](DiffBuilder& d) { d.move(12345, 1, 1, 1); }, ErrorCode::UnknownId,
     "moved_vertices.ids[1]"},
};

void PrintTo(const BadDiffCase& c, std::ostream* os) {
    *os << c.name;
}

class BadDiffTest : public MeshGraphTest, public ::testing::WithParamInterface<BadDiffCase> {};

TEST_P(BadDiffTest, IsRejectedWithItsFieldAndChangesNothing) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    const std::uint64_t hash = world.hash();
    const std::uint64_t revision = world.mesh(kMesh)->revision();
    DiffBuilder d;
    // Valid changes first, so a partial application would show.
    d.move(0, 9, 9, 9);
    d.colors.push_back({ElementKind::Vertex, {1}, {0x12345678u}});
    GetParam().make(d);
    const CommandResult result = apply(d);
    ASSERT_TRUE(result) << GetParam().name;
    EXPECT_EQ(result->code, GetParam().code) << result->message;
    EXPECT_EQ(result->field, GetParam().field) << result->message;
    EXPECT_FALSE(result->message.empty());
    EXPECT_EQ(world.hash(), hash);
    EXPECT_EQ(world.mesh(kMesh)->revision(), revision);
    EXPECT_EQ(graph().vertexCount(), 4u);
    EXPECT_EQ(graph().faceCount(), 4u);
}

INSTANTIATE_TEST_SUITE_P(Cases, BadDiffTest, ::testing::ValuesIn(kBadDiffs),
                         [](const auto& testInfo) {
                             std::string name = testInfo.param.name;
                             std::replace_if(
                                 name.begin(), name.end(), [](char c) { return !std::isalnum(c); },
                                 '_');
                             return name;
                         });

// --- Change tracking -----------------------------------------------------------------------

TEST_F(MeshGraphTest, ChangesSinceReportOnlyTheMovedVertex) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    const Mesh& mesh = *world.mesh(kMesh);
    const std::uint64_t seen = mesh.revision();
    EXPECT_TRUE(mesh.changesSince(0).full);
    DiffBuilder m;
    m.move(2, 0, 2, 0);
    ASSERT_FALSE(apply(m));
    const MeshChanges changes = mesh.changesSince(seen);
    EXPECT_FALSE(changes.full);
    EXPECT_FALSE(changes.topology);
    EXPECT_FALSE(changes.properties);
    const Slot s = mesh.graph().vertexSlot(VertexId{2});
    ASSERT_EQ(changes.vertices.size(), 1u);
    EXPECT_EQ(changes.vertices[0], (SlotRange{s, s + 1}));
    EXPECT_EQ(changes.vertexBits, kChangedPosition);
    EXPECT_TRUE(changes.edges.empty());
    EXPECT_TRUE(changes.triangles.empty());
    EXPECT_GT(changes.revision, seen);
    EXPECT_FALSE(mesh.changesSince(changes.revision).any());
}

TEST_F(MeshGraphTest, ChangesSinceReportTopologyAndTriangles) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    const Mesh& mesh = *world.mesh(kMesh);
    const std::uint64_t seen = mesh.revision();
    DiffBuilder d;
    d.removedFaces = {3};
    ASSERT_FALSE(apply(d));
    MeshChanges changes = mesh.changesSince(seen);
    EXPECT_TRUE(changes.topology);
    EXPECT_FALSE(changes.full);
    ASSERT_EQ(changes.triangles.size(), 1u);
    EXPECT_EQ(changes.triangles[0].end - changes.triangles[0].begin, 1u);
    MeshPropertiesUpdate props;
    props.name = "renamed";
    ASSERT_FALSE(world.setMeshProperties(kMesh, props));
    changes = mesh.changesSince(changes.revision);
    EXPECT_TRUE(changes.properties);
    EXPECT_FALSE(changes.topology);
}

TEST_F(MeshGraphTest, AddingManyFacesStaysIncremental) {
    DiffBuilder strip;
    for (std::uint32_t i = 0; i < 20002; ++i)
        strip.vertex(i, i / 2, i % 2, 0);
    ASSERT_FALSE(apply(strip));
    const std::uint64_t seen = world.mesh(kMesh)->revision();
    // 20,000 faces, each adding edges and a triangle: the journal coalesces the ranges.
    DiffBuilder faces;
    for (std::uint32_t i = 0; i + 2 < 20002; ++i) {
        faces.faceIds.push_back(i);
        faces.sizes.push_back(3);
        faces.faceVertices.insert(faces.faceVertices.end(), {i, i + 1, i + 2});
    }
    ASSERT_FALSE(apply(faces));
    const MeshChanges changes = world.mesh(kMesh)->changesSince(seen);
    EXPECT_FALSE(changes.full);
    EXPECT_TRUE(changes.topology);
    EXPECT_TRUE(changes.vertices.empty());
    ASSERT_EQ(changes.edges.size(), 1u);
    ASSERT_EQ(changes.triangles.size(), 1u);
    EXPECT_EQ(changes.triangles[0].end - changes.triangles[0].begin, 20000u);
}

TEST_F(MeshGraphTest, ClosedSurfaceFollowsAddedAndRemovedFaces) {
    EXPECT_FALSE(graph().isClosedSurface());  // no faces
    ASSERT_FALSE(apply(tetrahedronDiff()));
    EXPECT_TRUE(graph().isClosedSurface());
    EXPECT_EQ(graph().orientation(), 1);  // face (0 2 1) faces -z, away from the others

    DiffBuilder open;
    open.removedFaces = {3};
    ASSERT_FALSE(apply(open));
    EXPECT_FALSE(graph().isClosedSurface());

    DiffBuilder reversed;  // runs its edges the same way as its neighbours
    reversed.face(3, {1, 3, 2});
    ASSERT_FALSE(apply(reversed));
    EXPECT_FALSE(graph().isClosedSurface());

    DiffBuilder mended;
    mended.removedFaces = {3};
    mended.face(3, {1, 2, 3});
    ASSERT_FALSE(apply(mended));
    EXPECT_TRUE(graph().isClosedSurface());

    DiffBuilder extraEdge;  // an edge no face borders leaves the surface open
    extraEdge.vertex(4, 5, 5, 5);
    extraEdge.edge(200, 0, 4);
    ASSERT_FALSE(apply(extraEdge));
    EXPECT_FALSE(graph().isClosedSurface());
    DiffBuilder withoutIt;
    withoutIt.removedVertices = {4};
    ASSERT_FALSE(apply(withoutIt));
    EXPECT_TRUE(graph().isClosedSurface());

    DiffBuilder cut;  // removing a vertex removes its edges and faces
    cut.removedVertices = {3};
    ASSERT_FALSE(apply(cut));
    EXPECT_FALSE(graph().isClosedSurface());
    EXPECT_EQ(graph().faceCount(), 1u);
}

TEST_F(MeshGraphTest, HiddenFacesAreCounted) {
    ASSERT_FALSE(apply(tetrahedronDiff()));
    auto setVisible = [&](std::vector<std::uint32_t> on, std::vector<std::uint32_t> off) {
        DiffBuilder d;
        d.flags.push_back({ElementKind::Face, ElementFlag::Visible, std::move(on), std::move(off)});
        return apply(d);
    };
    ASSERT_FALSE(setVisible({}, {0, 2}));
    EXPECT_EQ(graph().hiddenFaceCount(), 2u);
    ASSERT_FALSE(setVisible({}, {0}));  // already hidden
    EXPECT_EQ(graph().hiddenFaceCount(), 2u);
    ASSERT_FALSE(setVisible({0}, {}));
    EXPECT_EQ(graph().hiddenFaceCount(), 1u);
    DiffBuilder remove;
    remove.removedFaces = {2};
    ASSERT_FALSE(apply(remove));
    EXPECT_EQ(graph().hiddenFaceCount(), 0u);
}

TEST_F(MeshGraphTest, OrientationIsTheSignOfTheEnclosedVolume) {
    DiffBuilder insideOut = tetrahedronDiff();
    for (std::size_t f = 0; f < 4; ++f)
        std::swap(insideOut.faceVertices[3 * f + 1], insideOut.faceVertices[3 * f + 2]);
    ASSERT_FALSE(apply(insideOut));
    EXPECT_TRUE(graph().isClosedSurface());
    EXPECT_EQ(graph().orientation(), -1);

    // Pushing the apex through the opposite face turns the (small) tetrahedron around.
    DiffBuilder through;
    through.move(3, 0, 0, -1);
    ASSERT_FALSE(apply(through));
    EXPECT_EQ(graph().orientation(), 1);
    // Far from the origin the sign is still found.
    DiffBuilder far = tetrahedronDiff();
    far.reset = true;
    for (std::size_t k = 0; k < far.positions.size(); ++k)
        far.positions[k] = far.positions[k] * 1e-3 + 1e6;
    ASSERT_FALSE(apply(far));
    EXPECT_EQ(graph().orientation(), 1);

    // Both sides of one triangle enclose nothing.
    DiffBuilder flat;
    flat.reset = true;
    flat.vertex(0, 0, 0, 0);
    flat.vertex(1, 1, 0, 0);
    flat.vertex(2, 0, 1, 0);
    flat.face(0, {0, 1, 2});
    flat.face(1, {0, 2, 1});
    ASSERT_FALSE(apply(flat));
    EXPECT_TRUE(graph().isClosedSurface());
    EXPECT_EQ(graph().orientation(), 0);
}

TEST(MeshGraphSurfaceTest, LargeMeshKeepsItsOrientationUnderMovesAndFlipsWhenMirrored) {
    // A torus grid of 2 x 200 x 180 = 72,000 triangles: beyond the recheck size.
    const std::uint32_t n = 200, m = 180;
    test::DiffBuilder d;
    for (std::uint32_t i = 0; i < n; ++i) {
        for (std::uint32_t j = 0; j < m; ++j) {
            const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
            const double r = 1.0 + 0.3 * std::cos(v);
            d.vertex(i * m + j, r * std::cos(u), r * std::sin(u), 0.3 * std::sin(v));
        }
    }
    d.uniformSize = 3;
    for (std::uint32_t i = 0; i < n; ++i) {
        for (std::uint32_t j = 0; j < m; ++j) {
            auto at = [&](std::uint32_t a, std::uint32_t b) { return (a % n) * m + b % m; };
            const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1),
                                e = at(i, j + 1);
            d.faceIds.push_back(std::uint32_t(d.faceIds.size()));
            d.faceVertices.insert(d.faceVertices.end(), {a, b, c});
            d.faceIds.push_back(std::uint32_t(d.faceIds.size()));
            d.faceVertices.insert(d.faceVertices.end(), {a, c, e});
        }
    }
    d.sizes.clear();
    MeshGraph g;
    const GraphDiffView view = d.view();
    ASSERT_FALSE(g.validate(view));
    g.apply(view, 1);
    ASSERT_GT(g.liveTriangleCount(), MeshGraph::kOrientationRecheckTriangles);
    ASSERT_TRUE(g.isClosedSurface());
    const int sign = g.orientation();
    ASSERT_NE(sign, 0);
    // Moving a vertex does not cost a pass over the mesh: the sign is kept.
    g.setPosition(0, 0, 0, 0, 2);
    EXPECT_EQ(g.orientation(), sign);
    const double mirror[3] = {-1, 1, 1}, none[3] = {0, 0, 0};
    g.transformPositions(mirror, none, 3);
    EXPECT_EQ(g.orientation(), -sign);
}

TEST_F(MeshGraphTest, JournalOverflowCollapsesToFull) {
    DiffBuilder d;
    for (std::uint32_t i = 0; i < 3 * ChangeJournal::kMaxEntries; ++i)
        d.vertex(i, i, 0, 0);
    ASSERT_FALSE(apply(d));
    const std::uint64_t seen = world.mesh(kMesh)->revision();
    // Moving every other vertex, one diff each, cannot coalesce into ranges.
    for (std::uint32_t i = 0; i < 2 * ChangeJournal::kMaxEntries; i += 2) {
        DiffBuilder m;
        m.move(i, 1, 1, 1);
        ASSERT_FALSE(apply(m));
    }
    EXPECT_TRUE(world.mesh(kMesh)->changesSince(seen).full);
}

}  // namespace
}  // namespace nb::viewer
