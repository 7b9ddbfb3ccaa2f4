// World-level tests: entities, clients, hash canonicality, transformations, selection,
// million-vertex meshes and their memory.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <limits>

#include "diff_builder.h"
#include "viewer/world/selection_report.h"
#include "viewer/world/world.h"

namespace nb::viewer {
namespace {

using test::DiffBuilder;
using test::tetrahedronDiff;

TEST(WorldTest, EntitiesAreKeyedByOwner) {
    World world;
    const ClientInstance a{1}, b{2};
    EXPECT_FALSE(world.createMesh({a, 1}, {}));
    EXPECT_FALSE(world.createMesh({b, 1}, {}));
    const CommandResult dup = world.createMesh({a, 1}, {});
    ASSERT_TRUE(dup);
    EXPECT_EQ(dup->code, ErrorCode::DuplicateId);
    EXPECT_EQ(world.meshes().size(), 2u);
    EXPECT_FALSE(world.destroyEntity(EntityKey::mesh({a, 1})));
    EXPECT_EQ(world.mesh({a, 1}), nullptr);
    EXPECT_NE(world.mesh({b, 1}), nullptr);
    const CommandResult gone = world.destroyEntity(EntityKey::mesh({a, 1}));
    ASSERT_TRUE(gone);
    EXPECT_EQ(gone->code, ErrorCode::UnknownId);
    EXPECT_EQ(gone->field, "entity.id");
}

TEST(WorldTest, PropertyValidation) {
    World world;
    MeshPropertiesUpdate bad;
    bad.opacity = 1.5f;
    CommandResult r = world.createMesh({{1}, 1}, bad);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->field, "properties.opacity");
    EXPECT_EQ(world.entityCount(), 0u);
    MeshPropertiesUpdate scale;
    scale.worldScale = glm::dvec3(1, 0, 1);
    r = world.createMesh({{1}, 1}, scale);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->field, "properties.world_scale");
    TextPropertiesUpdate text;
    text.color = glm::vec4(0, 0, std::numeric_limits<float>::quiet_NaN(), 1);
    r = world.createText({{1}, 1}, text);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->code, ErrorCode::NotFinite);
}

// Builds the same world for a client of the given instance, adding vertices in the given
// order, so hashes can be compared.
std::uint64_t buildWorld(ClientInstance client, bool reversed) {
    World world;
    world.clientConnected(client, "algorithm");
    MeshPropertiesUpdate props;
    props.name = "hull";
    EXPECT_FALSE(world.createMesh({client, 7}, props));
    DiffBuilder d;
    const std::uint32_t order[] = {0, 1, 2, 3};
    const double pos[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < 4; ++i) {
        const std::uint32_t v = reversed ? order[3 - i] : order[i];
        d.vertex(v, pos[v][0], pos[v][1], pos[v][2]);
    }
    d.face(0, {0, 2, 1});
    d.face(1, {0, 1, 3});
    d.face(2, {0, 3, 2});
    d.face(3, {1, 2, 3});
    d.firstImplicitEdgeId = 100;
    EXPECT_FALSE(world.applyGraphDiff({client, 7}, d.view()));
    TextPropertiesUpdate text;
    text.text = "step 1";
    EXPECT_FALSE(world.createText({client, 1}, text));
    return world.hash();
}

TEST(WorldTest, HashIgnoresClientInstanceAndInsertionOrder) {
    EXPECT_EQ(buildWorld({111}, false), buildWorld({999}, false));
    // Reversed insertion gives other edge ids? No: edges come from faces, which are the same.
    EXPECT_EQ(buildWorld({111}, false), buildWorld({111}, true));
}

TEST(WorldTest, HashSeesEveryChange) {
    World world;
    const ClientInstance c{5};
    world.clientConnected(c, "a");
    ASSERT_FALSE(world.createMesh({c, 1}, {}));
    ASSERT_FALSE(world.applyGraphDiff({c, 1}, tetrahedronDiff().view()));
    std::vector<std::uint64_t> hashes{world.hash()};
    DiffBuilder move;
    move.move(1, 1, 0, 1e-12);
    ASSERT_FALSE(world.applyGraphDiff({c, 1}, move.view()));
    hashes.push_back(world.hash());
    DiffBuilder color;
    color.colors.push_back({ElementKind::Edge, {100}, {0x010203FFu}});
    ASSERT_FALSE(world.applyGraphDiff({c, 1}, color.view()));
    hashes.push_back(world.hash());
    DiffBuilder label;
    label.labels.push_back({ElementKind::Face, {1}, {"f"}});
    ASSERT_FALSE(world.applyGraphDiff({c, 1}, label.view()));
    hashes.push_back(world.hash());
    MeshPropertiesUpdate props;
    props.renderMode = kRenderFaces;
    ASSERT_FALSE(world.setMeshProperties({c, 1}, props));
    hashes.push_back(world.hash());
    // Connection state and selection are not part of the hash.
    const std::uint64_t before = world.hash();
    world.clientDisconnected(c);
    const VertexId v{1};
    world.setVerticesSelected({c, 1}, std::span(&v, 1), true);
    EXPECT_EQ(world.hash(), before);
    std::sort(hashes.begin(), hashes.end());
    EXPECT_EQ(std::unique(hashes.begin(), hashes.end()), hashes.end());
}

TEST(WorldTest, HashFollowsTheContentOfEachMesh) {
    // Each mesh's part is remembered per revision: every kind of change still shows, and
    // putting the content back gives the old hash back.
    World world;
    const ClientInstance c{5};
    world.clientConnected(c, "a");
    for (std::uint32_t id : {1u, 2u}) {
        ASSERT_FALSE(world.createMesh({c, id}, {}));
        ASSERT_FALSE(world.applyGraphDiff({c, id}, tetrahedronDiff().view()));
    }
    const std::uint64_t start = world.hash();
    EXPECT_EQ(world.hash(), start);
    DiffBuilder away, back;
    away.move(1, 2, 0, 0);
    back.move(1, 1, 0, 0);
    ASSERT_FALSE(world.applyGraphDiff({c, 2}, away.view()));
    const std::uint64_t moved = world.hash();
    EXPECT_NE(moved, start);
    ASSERT_FALSE(world.applyGraphDiff({c, 2}, back.view()));
    EXPECT_EQ(world.hash(), start);
    // A viewer-side edit (animations, the vertex editor) goes through editableGraph.
    std::uint64_t revision = 0;
    MeshGraph* graph = world.editableGraph({c, 1}, &revision);
    ASSERT_NE(graph, nullptr);
    graph->setPosition(graph->vertexSlot(VertexId{1}), 2, 0, 0, revision);
    EXPECT_NE(world.hash(), start);
    EXPECT_NE(world.hash(), moved);  // the other mesh moved this time
    graph = world.editableGraph({c, 1}, &revision);
    graph->setPosition(graph->vertexSlot(VertexId{1}), 1, 0, 0, revision);
    EXPECT_EQ(world.hash(), start);
}

TEST(WorldTest, DisconnectKeepsEntitiesAndResyncRemovesThem) {
    World world;
    const ClientInstance c{5};
    world.clientConnected(c, "a");
    ASSERT_FALSE(world.createMesh({c, 1}, {}));
    world.clientDisconnected(c);
    EXPECT_FALSE(world.isClientConnected(c));
    EXPECT_NE(world.mesh({c, 1}), nullptr);
    world.removeClientEntities(c);
    EXPECT_EQ(world.entityCount(), 0u);
}

TEST(WorldTest, ApplyTransformationIsExact) {
    World world;
    const MeshKey key{{3}, 1};
    MeshPropertiesUpdate props;
    props.worldScale = glm::dvec3(2, 1, 0.5);
    props.worldPosition = glm::dvec3(1, 0, 0.25);
    ASSERT_FALSE(world.createMesh(key, props));
    DiffBuilder d;
    d.vertex(0, 1.0 / 3, 1, 2);
    d.exact = {"1/3", "+1", "2"};
    d.vertex(1, 1, 1, 1);
    d.exact.insert(d.exact.end(), {"1", "1", "1"});
    ASSERT_FALSE(world.applyGraphDiff(key, d.view()));
    ASSERT_FALSE(world.applyTransformation(key));
    const MeshGraph& g = world.mesh(key)->graph();
    EXPECT_EQ(g.exact(g.vertexSlot(VertexId{0})), "5/3\n1\n5/4");
    EXPECT_EQ(g.positions()[3 * g.vertexSlot(VertexId{0})], 2.0 / 3 + 1);
    EXPECT_EQ(world.mesh(key)->properties().worldScale, glm::dvec3(1.0));
    EXPECT_EQ(world.mesh(key)->properties().worldPosition, glm::dvec3(0.0));
}

TEST(WorldTest, Selection) {
    World world;
    const MeshKey key{{3}, 1};
    ASSERT_FALSE(world.createMesh(key, {}));
    ASSERT_FALSE(world.applyGraphDiff(key, tetrahedronDiff().view()));
    const VertexId picked[] = {{3}, {1}};
    world.setVerticesSelected(key, picked, true);
    world.setEntitySelected(EntityKey::mesh(key), true);
    Selection s = world.selection();
    ASSERT_EQ(s.entities.size(), 1u);
    ASSERT_EQ(s.vertices.size(), 1u);
    // In the order selected: Merge Vertices keeps the first one's position.
    EXPECT_EQ(s.vertices[0].vertices, (std::vector<VertexId>{{3}, {1}}));
    const VertexId more[] = {{0}, {3}};
    world.setVerticesSelected(key, more, true);  // 3 is selected already: it keeps its place
    EXPECT_EQ(world.selection().vertices[0].vertices, (std::vector<VertexId>{{3}, {1}, {0}}));
    world.setVerticesSelected(key, std::span(&picked[0], 1), false);
    world.setVerticesSelected(key, std::span(&picked[0], 1), true);  // 3 again: now last
    EXPECT_EQ(world.selection().vertices[0].vertices, (std::vector<VertexId>{{1}, {0}, {3}}));
    world.clearVertexSelection(key);
    EXPECT_TRUE(world.selection().vertices.empty());
    world.setVerticesSelected(key, picked, true);
    world.clearSelection();
    s = world.selection();
    EXPECT_TRUE(s.entities.empty());
    EXPECT_TRUE(s.vertices.empty());
}

TEST(WorldTest, SelectionReportShowsMeshesAndExactVertices) {
    World world;
    EXPECT_NE(selectionReport(world).find("Nothing is selected"), std::string::npos);
    const ClientInstance client{3};
    world.clientConnected(client, "hull demo");
    const MeshKey key{client, 1};
    MeshPropertiesUpdate props;
    props.name = "Convex Hull";
    ASSERT_FALSE(world.createMesh(key, props));
    DiffBuilder d;
    d.vertex(0, 1.0 / 3, 0.1, 2);
    d.exact = {"1/3", "1/10", "2"};
    d.vertex(1, 1, 0, 0);
    d.exact.insert(d.exact.end(), {"1", "0", "0"});
    d.vertex(2, 0, 1, 0);
    d.exact.insert(d.exact.end(), {"0", "1", "0"});
    d.face(0, {0, 1, 2});
    d.labels.push_back({ElementKind::Vertex, {0}, {"apex"}});
    ASSERT_FALSE(world.applyGraphDiff(key, d.view()));
    world.setEntitySelected(EntityKey::mesh(key), true);
    const VertexId picked[] = {{0}, {2}};
    world.setVerticesSelected(key, picked, true);

    const std::string report = selectionReport(world);
    EXPECT_NE(report.find("Mesh 1 \"Convex Hull\" of client 'hull demo'"), std::string::npos)
        << report;
    EXPECT_NE(report.find("3 vertices, 3 edges, 1 faces"), std::string::npos) << report;
    // The shortest decimals that read back as the doubles, and the exact values beside.
    EXPECT_NE(report.find("vertex 0  (0.3333333333333333, 0.1, 2)  exact (1/3, 1/10, 2)  "
                          "label \"apex\""),
              std::string::npos)
        << report;
    EXPECT_NE(report.find("vertex 2  (0, 1, 0)  exact (0, 1, 0)"), std::string::npos) << report;
    EXPECT_EQ(report.find("vertex 1 "), std::string::npos) << report;
    // Long selections are cut short, and say how many were left out.
    const std::string shortReport = selectionReport(world, 1);
    EXPECT_EQ(shortReport.find("vertex 2 "), std::string::npos) << shortReport;
    EXPECT_NE(shortReport.find("... and 1 more vertices"), std::string::npos) << shortReport;
    world.clientDisconnected(client);
    EXPECT_NE(selectionReport(world).find("(disconnected)"), std::string::npos);
}

// A grid of n x n vertices and 2 (n-1)^2 triangles, as one reset diff.
DiffBuilder grid(std::uint32_t n) {
    DiffBuilder d;
    d.reset = true;
    d.positions.reserve(std::size_t(n) * n * 3);
    for (std::uint32_t y = 0; y < n; ++y) {
        for (std::uint32_t x = 0; x < n; ++x) {
            d.positions.insert(d.positions.end(), {double(x), double(y), 0.0});
        }
    }
    d.uniformSize = 3;
    d.faceVertices.reserve(std::size_t(n - 1) * (n - 1) * 6);
    for (std::uint32_t y = 0; y + 1 < n; ++y) {
        for (std::uint32_t x = 0; x + 1 < n; ++x) {
            const std::uint32_t v = y * n + x;
            d.faceVertices.insert(d.faceVertices.end(), {v, v + 1, v + n + 1, v, v + n + 1, v + n});
        }
    }
    return d;
}

// Applies 2000 single-vertex moves to a mesh; returns the seconds they took.
double timeMoves(World& world, MeshKey key, std::uint32_t vertexCount) {
    const auto start = std::chrono::steady_clock::now();
    for (std::uint32_t i = 0; i < 2000; ++i) {
        DiffBuilder move;
        move.move((i * 7919u) % vertexCount, double(i), 0, 0);
        EXPECT_FALSE(world.applyGraphDiff(key, move.view()));
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(WorldTest, MillionVertexMeshAppliesAndOneMoveStaysSmall) {
    double smallSecs = 0;
    {
        World small;
        const MeshKey key{{1}, 1};
        ASSERT_FALSE(small.createMesh(key, {}));
        ASSERT_FALSE(small.applyGraphDiff(key, grid(32).view()));  // ~1,000 vertices
        smallSecs = timeMoves(small, key, 32 * 32);
    }
    World world;
    const MeshKey key{{1}, 1};
    ASSERT_FALSE(world.createMesh(key, {}));
    const std::size_t emptyBytes = world.memoryBytes();
    {
        const DiffBuilder big = grid(1000);  // 1,000,000 vertices, 1,996,002 triangles
        ASSERT_FALSE(world.applyGraphDiff(key, big.view()));
    }
    const MeshGraph& g = world.mesh(key)->graph();
    ASSERT_EQ(g.vertexCount(), 1000000u);
    ASSERT_EQ(g.faceCount(), 2u * 999 * 999);
    EXPECT_EQ(g.edgeCount(), 999u * 1000 * 2 + 999u * 999);
    const double bytesPerTriangle =
        double(world.memoryBytes() - emptyBytes) / double(g.liveTriangleCount());
    std::printf("world memory: %.1f bytes per triangle (%zu bytes)\n", bytesPerTriangle,
                world.memoryBytes());
    EXPECT_LT(bytesPerTriangle, 100.0);

    const std::uint64_t seen = world.mesh(key)->revision();
    DiffBuilder move;
    move.move(500500, 1, 2, 3);
    ASSERT_FALSE(world.applyGraphDiff(key, move.view()));
    const MeshChanges changes = world.mesh(key)->changesSince(seen);
    EXPECT_FALSE(changes.full);
    EXPECT_FALSE(changes.topology);
    ASSERT_EQ(changes.vertices.size(), 1u);
    EXPECT_EQ(changes.vertices[0].end - changes.vertices[0].begin, 1u);

    const double largeSecs = timeMoves(world, key, 1000000);
    std::printf("2000 single-vertex moves: %.4f s on 1k vertices, %.4f s on 1M vertices\n",
                smallSecs, largeSecs);
    // Generous: cache misses make the large mesh somewhat slower; a rebuild per diff would
    // make it a thousand times slower.
    EXPECT_LT(largeSecs, smallSecs * 20 + 0.05);

    // A removal builds the incidence once; later removals stay local.
    DiffBuilder remove;
    remove.removedVertices = {0};
    ASSERT_FALSE(world.applyGraphDiff(key, remove.view()));
    EXPECT_EQ(g.vertexCount(), 999999u);
    EXPECT_EQ(g.faceCount(), 2u * 999 * 999 - 2);
}

}  // namespace
}  // namespace nb::viewer
