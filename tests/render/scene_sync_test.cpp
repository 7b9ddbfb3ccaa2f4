// The world -> render scene adapter without any GL context: the render meshes keep every
// write queued until a renderer uploads it, so what the scene sync wrote can be read back
// on the CPU (RenderMesh::queued*). No display, no EGL, no QGuiApplication.
#include "viewer/scene/scene_sync.h"
#include "viewer/render/render_scene.h"

#include "unit_cube.h"
#include "viewer/world/world.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#ifdef EPOXY_GL_H
#error "the scene sync's headers must not bring GL declarations"
#endif

namespace nb::viewer::scene {
namespace {

const MeshKey kCube{ClientInstance{42}, 1};
const MeshKey kOther{ClientInstance{42}, 2};

// A unit cube as a client sends it: 8 vertices, 6 quads, the 12 edges implied.
void addCube(World& world, MeshKey key) {
    ASSERT_FALSE(world.createMesh(key, MeshPropertiesUpdate{}).has_value());
    const GraphDiffView diff = nb::testing::unitCubeDiff();
    const CommandResult result = world.applyGraphDiff(key, diff);
    ASSERT_FALSE(result.has_value()) << result->message;
}

class SceneSyncTest : public ::testing::Test {
protected:
    World _world;
    render::RenderScene _scene;
    SceneSync _sync{_scene};
};

TEST_F(SceneSyncTest, FullReadFillsTheRenderMesh) {
    addCube(_world, kCube);
    const SceneSyncStats stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesCreated, 1u);
    EXPECT_EQ(stats.meshesFullyRead, 1u);
    EXPECT_EQ(_scene.meshCount(), 1u);
    const render::RenderMesh* mesh = _sync.renderMesh(kCube);
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->vertexCount(), 8u);
    EXPECT_EQ(mesh->triangleCount(), 12u);  // six quads, fan-triangulated
    EXPECT_EQ(mesh->edgeCount(), 12u);      // implicit edges

    const auto positions = mesh->queuedVertexPositions(0, 8);
    ASSERT_TRUE(positions.has_value());
    EXPECT_EQ((*positions)[0], glm::vec3(-0.5f, -0.5f, -0.5f));
    EXPECT_EQ((*positions)[7], glm::vec3(-0.5f, 0.5f, 0.5f));
    // The first quad (0, 3, 2, 1) as a fan from its first vertex.
    const auto triangles = mesh->queuedTriangles(0, 2);
    ASSERT_TRUE(triangles.has_value());
    EXPECT_EQ((*triangles)[0], glm::uvec3(0, 3, 2));
    EXPECT_EQ((*triangles)[1], glm::uvec3(0, 2, 1));
    // Every face in the mesh's default colour, opaque.
    const auto colors = mesh->queuedTriangleColors(0, 12);
    ASSERT_TRUE(colors.has_value());
    for (const render::Rgba8& color : *colors) {
        EXPECT_EQ(color, (*colors)[0]);
    }
    EXPECT_EQ((*colors)[0].a, 255);
    ASSERT_TRUE(mesh->queuedEdgeColors(0, 12).has_value());
    ASSERT_TRUE(mesh->queuedVertexColors(0, 8).has_value());
}

TEST_F(SceneSyncTest, ChangesPropagate) {
    addCube(_world, kCube);
    _sync.update(_world);
    const render::RenderMesh* mesh = _sync.renderMesh(kCube);
    ASSERT_NE(mesh, nullptr);
    const render::Rgba8 before = mesh->queuedTriangleColors(0, 1)->front();

    // Nothing changed: nothing to do.
    SceneSyncStats stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesUpdated + stats.meshesFullyRead, 0u);

    // Face 1 red: its two triangles (slots 2 and 3) change, the others keep their colour.
    const std::uint32_t faces[] = {1};
    const std::uint32_t red[] = {0xFF0000FFu};
    GraphDiffView recolor;
    recolor.colors.push_back({ElementKind::Face, faces, red});
    ASSERT_FALSE(_world.applyGraphDiff(kCube, recolor).has_value());
    stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesUpdated, 1u);
    EXPECT_EQ(stats.meshesFullyRead, 0u);
    const auto colors = mesh->queuedTriangleColors(0, 12);
    ASSERT_TRUE(colors.has_value());
    const render::Rgba8 kRed{255, 0, 0, 255};
    for (std::uint32_t slot = 0; slot < 12; ++slot) {
        EXPECT_EQ((*colors)[slot], slot == 2 || slot == 3 ? kRed : before) << "triangle " << slot;
    }

    // A moved vertex.
    const std::uint32_t ids[] = {6};
    const double to[] = {0.9, 0.9, 0.9};
    ASSERT_FALSE(_world.moveVertices(kCube, ids, to).has_value());
    _sync.update(_world);
    EXPECT_EQ(mesh->queuedVertexPositions(6, 1)->front(), glm::vec3(0.9f));

    // Hidden: the style says so, the data stays.
    MeshPropertiesUpdate hide;
    hide.visible = false;
    ASSERT_FALSE(_world.setMeshProperties(kCube, hide).has_value());
    _sync.update(_world);
    EXPECT_FALSE(mesh->style.visible);
    EXPECT_EQ(mesh->vertexCount(), 8u);
}

TEST_F(SceneSyncTest, RemovedMeshesAreRemoved) {
    addCube(_world, kCube);
    addCube(_world, kOther);
    _sync.update(_world);
    EXPECT_EQ(_scene.meshCount(), 2u);
    ASSERT_FALSE(_world.destroyEntity(EntityKey::mesh(kCube)).has_value());
    const SceneSyncStats stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesDestroyed, 1u);
    EXPECT_EQ(_scene.meshCount(), 1u);
    EXPECT_EQ(_sync.renderMesh(kCube), nullptr);
    EXPECT_NE(_sync.renderMesh(kOther), nullptr);
}

}  // namespace
}  // namespace nb::viewer::scene
