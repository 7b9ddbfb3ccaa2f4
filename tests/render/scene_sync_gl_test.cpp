// The world -> render scene adapter: full reads, incremental updates of exactly the
// changed bytes, hiding, destruction and re-creation.
#include "gl_test_context.h"
#include "image_compare.h"
#include "test_scenes.h"
#include "viewer/render/offscreen_renderer.h"
#include "viewer/scene/label_image.h"
#include "viewer/scene/scene_sync.h"

#include "unit_cube.h"
#include "viewer/world/world.h"

#include <QGuiApplication>

#include <functional>

namespace nb::viewer::scene {
namespace {

const MeshKey kCube{ClientInstance{42}, 1};

// A unit cube as a client sends it: 8 vertices, 6 quads, the 12 edges implied.
void addCube(World& world, MeshKey key) {
    ASSERT_FALSE(world.createMesh(key, MeshPropertiesUpdate{}).has_value());
    const GraphDiffView diff = nb::testing::unitCubeDiff();
    const CommandResult result = world.applyGraphDiff(key, diff);
    ASSERT_FALSE(result.has_value()) << result->message;
}

// The labels' fonts come from Qt, which needs a QGuiApplication (no display).
void ensureGuiApplication() {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "nb_render_scene_sync_test";
    static char* argv[] = {name, nullptr};
    static QGuiApplication app(argc, argv);
}

class SceneSyncGlTest : public render::testing::GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        std::string error;
        ASSERT_TRUE(_renderer.initialize(error)) << error;
        input::Bounds bounds;
        bounds.add(glm::vec3(-0.5f));
        bounds.add(glm::vec3(0.5f));
        _camera.frame(bounds, 1.0f);
    }
    void TearDown() override {
        _scene.releaseGl();
        _renderer.releaseGl();
        GlTest::TearDown();
    }
    render::RgbaImage draw() {
        std::string error;
        auto image = render::renderImage(
            _renderer, _scene, render::testing::frameFor(_camera, {64, 64}), {64, 64}, {}, error);
        EXPECT_TRUE(image.has_value()) << error;
        return image.value_or(render::RgbaImage{});
    }
    static long long differing(const render::RgbaImage& a, const render::RgbaImage& b) {
        return render::testing::compareImages(a, b, {}).differingPixels;
    }

    World _world;
    render::Renderer _renderer;
    render::RenderScene _scene;
    SceneSync _sync{_scene};
    input::Camera _camera;
};

TEST_F(SceneSyncGlTest, FullReadThenOnlyTheMovedVertex) {
    const render::RgbaImage empty = draw();
    addCube(_world, kCube);
    SceneSyncStats stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesCreated, 1u);
    EXPECT_EQ(stats.meshesFullyRead, 1u);
    const render::RenderMesh* mesh = _sync.renderMesh(kCube);
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->vertexCount(), 8u);
    EXPECT_EQ(mesh->triangleCount(), 12u);  // six quads, fan-triangulated
    EXPECT_EQ(mesh->edgeCount(), 12u);      // implicit edges
    const render::RgbaImage cube = draw();
    EXPECT_GT(differing(empty, cube), 200);

    // Nothing changed: nothing to do.
    stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesUpdated + stats.meshesFullyRead, 0u);

    const std::uint64_t before = mesh->stats().uploadedBytes;
    const std::uint32_t ids[] = {6};
    const double to[] = {0.9, 0.9, 0.9};
    ASSERT_FALSE(_world.moveVertices(kCube, ids, to).has_value());
    stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesUpdated, 1u);
    EXPECT_EQ(stats.meshesFullyRead, 0u);
    const render::RgbaImage moved = draw();
    EXPECT_EQ(mesh->stats().uploadedBytes - before, sizeof(glm::vec3));
    EXPECT_GT(differing(cube, moved), 10);
    const input::Bounds bounds = SceneSync::worldBounds(_world);
    EXPECT_FLOAT_EQ(bounds.max.x, 0.9f);
}

TEST_F(SceneSyncGlTest, ColorsHidingAndProperties) {
    addCube(_world, kCube);
    _sync.update(_world);
    const render::RgbaImage cube = draw();
    const render::RenderMesh* mesh = _sync.renderMesh(kCube);
    ASSERT_NE(mesh, nullptr);

    // One face recolored: its two triangles' colors (8 bytes), nothing else.
    std::uint64_t before = mesh->stats().uploadedBytes;
    const std::uint32_t faces[] = {0, 1, 2, 3, 4, 5};
    const std::uint32_t red[] = {0xFF0000FFu, 0xFF0000FFu, 0xFF0000FFu,
                                 0xFF0000FFu, 0xFF0000FFu, 0xFF0000FFu};
    GraphDiffView recolor;
    recolor.colors.push_back({ElementKind::Face, std::span(faces, 1), std::span(red, 1)});
    ASSERT_FALSE(_world.applyGraphDiff(kCube, recolor).has_value());
    _sync.update(_world);
    const render::RgbaImage recolored = draw();
    EXPECT_LE(mesh->stats().uploadedBytes - before, 2 * sizeof(render::Rgba8));
    EXPECT_GT(mesh->stats().uploadedBytes - before, 0u);

    // Mesh properties: invisible costs no upload and draws nothing.
    before = mesh->stats().uploadedBytes;
    MeshPropertiesUpdate hide;
    hide.visible = false;
    ASSERT_FALSE(_world.setMeshProperties(kCube, hide).has_value());
    _sync.update(_world);
    EXPECT_FALSE(mesh->style.visible);
    const render::RgbaImage hidden = draw();
    EXPECT_EQ(mesh->stats().uploadedBytes, before);
    MeshPropertiesUpdate show;
    show.visible = true;
    show.renderMode = kRenderEdges;
    ASSERT_FALSE(_world.setMeshProperties(kCube, show).has_value());
    _sync.update(_world);
    EXPECT_TRUE(mesh->style.visible);
    EXPECT_FALSE(mesh->style.showFaces);
    EXPECT_TRUE(mesh->style.showEdges);
    EXPECT_GT(differing(cube, draw()), 100);

    // A removed face's triangles are hidden (the slots stay).
    show.renderMode = kRenderAll;
    ASSERT_FALSE(_world.setMeshProperties(kCube, show).has_value());
    GraphDiffView remove;
    remove.removedFaces = std::span(faces, 6);
    ASSERT_FALSE(_world.applyGraphDiff(kCube, remove).has_value());
    _sync.update(_world);
    mesh = _sync.renderMesh(kCube);
    ASSERT_NE(mesh, nullptr);
    const render::RgbaImage noFaces = draw();
    EXPECT_GT(differing(recolored, noFaces), 200);
}

TEST_F(SceneSyncGlTest, ClosedMeshesWithAKnownOutsideMayBeCulled) {
    addCube(_world, kCube);
    _sync.update(_world);
    auto culling = [&] {
        _sync.update(_world);
        return _sync.renderMesh(kCube)->style.culling;
    };
    EXPECT_EQ(culling(), render::FaceCulling::BackOfCcw);
    auto apply = [&](auto&& edit) {
        GraphDiffView diff;
        edit(diff);
        const CommandResult result = _world.applyGraphDiff(kCube, diff);
        ASSERT_FALSE(result.has_value()) << result->message;
    };
    // A hidden face opens the cube to view.
    const std::uint32_t top[] = {1};
    apply([&](GraphDiffView& d) {
        d.flags.push_back({ElementKind::Face, ElementFlag::Visible, {}, top});
    });
    EXPECT_EQ(culling(), render::FaceCulling::None);
    apply([&](GraphDiffView& d) {
        d.flags.push_back({ElementKind::Face, ElementFlag::Visible, top, {}});
    });
    EXPECT_EQ(culling(), render::FaceCulling::BackOfCcw);
    // Mirrored through z = 0 it is inside out.
    const std::uint32_t ids[] = {0, 1, 2, 3, 4, 5, 6, 7};
    static const double mirrored[] = {-0.5, -0.5, 0.5, 0.5, -0.5, 0.5,  0.5,  0.5,
                                      0.5,  -0.5, 0.5, 0.5, -0.5, -0.5, -0.5, 0.5,
                                      -0.5, -0.5, 0.5, 0.5, -0.5, -0.5, 0.5,  -0.5};
    apply([&](GraphDiffView& d) {
        d.movedVertices.ids = ids;
        d.movedVertices.positions = mirrored;
    });
    EXPECT_EQ(culling(), render::FaceCulling::BackOfCw);
    // Without a face it is open.
    const std::uint32_t face[] = {0};
    apply([&](GraphDiffView& d) { d.removedFaces = face; });
    EXPECT_EQ(culling(), render::FaceCulling::None);
}

TEST_F(SceneSyncGlTest, TextsBecomeLabelsThatFollowTheirProperties) {
    const TextKey key{ClientInstance{42}, 5};
    TextPropertiesUpdate props;
    props.text = "hull";
    props.worldPosition = glm::dvec3(-0.25, -0.125, 0.0);
    props.size = 0.3f;
    props.color = glm::vec4(0.9f, 0.1f, 0.1f, 1.0f);
    ASSERT_FALSE(_world.createText(key, props).has_value());

    ensureGuiApplication();
    _sync.update(_world);
    ASSERT_EQ(_scene.labelCount(), 1u);
    const render::RenderLabel* label = _scene.findLabel({1});
    ASSERT_NE(label, nullptr);
    EXPECT_EQ(label->anchor, glm::vec3(-0.25f, -0.125f, 0.0f));
    EXPECT_EQ(label->height, 0.3f);
    EXPECT_EQ(label->color, glm::vec4(0.9f, 0.1f, 0.1f, 1.0f));
    EXPECT_EQ(label->image.height, kLabelPixelHeight);
    const int shortWidth = label->image.width;
    long long inked = 0;  // pixels the glyphs cover
    for (std::size_t i = 3; i < label->image.pixels.size(); i += 4)
        inked += label->image.pixels[i] > 0;
    EXPECT_GT(inked, 50);
    EXPECT_LT(inked, label->image.width * label->image.height / 2);
    const render::RgbaImage withLabel = draw();

    // A longer text makes a wider image; hiding or destroying the text removes the label.
    TextPropertiesUpdate longer;
    longer.text = "convex hull of the points";
    ASSERT_FALSE(_world.setTextProperties(key, longer).has_value());
    _sync.update(_world);
    ASSERT_NE(_scene.findLabel({1}), nullptr);
    EXPECT_GT(_scene.findLabel({1})->image.width, 3 * shortWidth);
    TextPropertiesUpdate hide;
    hide.visible = false;
    ASSERT_FALSE(_world.setTextProperties(key, hide).has_value());
    _sync.update(_world);
    EXPECT_EQ(_scene.labelCount(), 0u);
    EXPECT_GT(differing(withLabel, draw()), 0);
    hide.visible = true;
    ASSERT_FALSE(_world.setTextProperties(key, hide).has_value());
    _sync.update(_world);
    EXPECT_EQ(_scene.labelCount(), 1u);
    ASSERT_FALSE(_world.destroyEntity(EntityKey::text(key)).has_value());
    _sync.update(_world);
    EXPECT_EQ(_scene.labelCount(), 0u);

    // Megabytes of text make one line no wider than the widest image, and many wide
    // labels stop at the budget instead of taking the memory.
    TextPropertiesUpdate huge;
    huge.text = std::string(8u << 20, 'W') + "\nsecond line";
    for (std::uint32_t i = 0; i < 80; ++i)
        ASSERT_FALSE(_world.createText(TextKey{ClientInstance{42}, 100 + i}, huge).has_value());
    _sync.update(_world);
    EXPECT_GT(_scene.labelCount(), 0u);
    EXPECT_LT(_scene.labelCount(), 80u);
    std::size_t bytes = 0;
    for (std::uint64_t id = 1; id < 200; ++id) {
        if (const render::RenderLabel* l = _scene.findLabel({id})) {
            EXPECT_LE(l->image.width, kLabelMaxWidth);
            bytes += l->image.pixels.size();
        }
    }
    EXPECT_LE(bytes, std::size_t(64) << 20);
}

TEST_F(SceneSyncGlTest, ElementLabelsSitOnTheirElementsAndFollowThem) {
    ensureGuiApplication();
    addCube(_world, kCube);
    MeshPropertiesUpdate placed;
    placed.worldPosition = glm::dvec3(1.0, 0.0, 0.0);
    placed.worldScale = glm::dvec3(2.0);
    ASSERT_FALSE(_world.setMeshProperties(kCube, placed).has_value());
    auto apply = [&](const std::function<void(GraphDiffView&)>& fill) {
        GraphDiffView diff;
        fill(diff);
        const CommandResult result = _world.applyGraphDiff(kCube, diff);
        ASSERT_FALSE(result.has_value()) << result->message;
        _sync.update(_world);
    };
    const std::uint32_t vertices[] = {0, 6}, edge[] = {0}, face[] = {0};
    apply([&](GraphDiffView& d) {
        d.labels.push_back({ElementKind::Vertex, vertices, {"v0", "v6"}});
        d.labels.push_back({ElementKind::Edge, edge, {"e0"}});
        d.labels.push_back({ElementKind::Face, face, {"f0"}});
    });
    ASSERT_EQ(_scene.labelCount(), 4u);
    // Ids in order of kind, then element: v0, v6, e0, f0.
    const render::RenderLabel* v0 = _scene.findLabel({1});
    const render::RenderLabel* v6 = _scene.findLabel({2});
    const render::RenderLabel* e0 = _scene.findLabel({3});
    const render::RenderLabel* f0 = _scene.findLabel({4});
    ASSERT_TRUE(v0 && v6 && e0 && f0);
    // World positions: local * 2 + (1, 0, 0).
    EXPECT_EQ(v0->anchor, glm::vec3(0.0f, -1.0f, -1.0f));
    EXPECT_EQ(v6->anchor, glm::vec3(2.0f, 1.0f, 1.0f));
    EXPECT_EQ(f0->anchor, glm::vec3(1.0f, 0.0f, -1.0f));  // centroid of the face 0, 3, 2, 1
    const MeshGraph& graph = _world.mesh(kCube)->graph();
    const Slot edgeSlot = graph.edgeSlot(EdgeId{0});
    const glm::dvec3 middle = 0.5 * (graph.position(graph.edgeEndpoints()[2 * edgeSlot]) +
                                     graph.position(graph.edgeEndpoints()[2 * edgeSlot + 1]));
    EXPECT_EQ(e0->anchor, glm::vec3(middle * 2.0 + glm::dvec3(1.0, 0.0, 0.0)));
    EXPECT_EQ(v0->heightPx, kElementLabelDrawnHeight);
    EXPECT_EQ(v0->image.height, kElementLabelPixelHeight);
    EXPECT_EQ(v0->offsetPx, ElementLabels::kVertexOffsetPx);
    EXPECT_LT(f0->offsetPx.x, 0.0f);  // centred on the face
    EXPECT_EQ(v0->color, ElementLabels::kColor);
    _camera.frame(SceneSync::worldBounds(_world), 1.0f);
    const render::RgbaImage unlabelled = [&] {
        render::RenderScene plain;
        SceneSync sync{plain};
        World world;
        addCube(world, kCube);
        EXPECT_FALSE(world.setMeshProperties(kCube, placed).has_value());
        sync.update(world);
        std::string error;
        auto image = render::renderImage(
            _renderer, plain, render::testing::frameFor(_camera, {64, 64}), {64, 64}, {}, error);
        plain.releaseGl();
        return image.value_or(render::RgbaImage{});
    }();
    EXPECT_GT(differing(unlabelled, draw()), 10);

    // A moved vertex moves its label and those of its edges and faces, images kept.
    const std::uint32_t moved[] = {0};
    const double to[] = {-1.5, -0.5, -0.5};
    apply([&](GraphDiffView& d) {
        d.movedVertices.ids = moved;
        d.movedVertices.positions = to;
    });
    EXPECT_EQ(_scene.labelCount(), 4u);
    ASSERT_NE(_scene.findLabel({1}), nullptr);
    EXPECT_EQ(_scene.findLabel({1})->anchor, glm::vec3(-2.0f, -1.0f, -1.0f));
    EXPECT_EQ(_scene.findLabel({4})->anchor, glm::vec3(0.5f, 0.0f, -1.0f));

    // A new text replaces only its own label; "" removes one.
    const std::uint32_t six[] = {6};
    apply([&](GraphDiffView& d) { d.labels.push_back({ElementKind::Vertex, six, {"six"}}); });
    EXPECT_EQ(_scene.labelCount(), 4u);
    EXPECT_EQ(_scene.findLabel({2}), nullptr);
    ASSERT_NE(_scene.findLabel({5}), nullptr);
    EXPECT_NE(_scene.findLabel({1}), nullptr);
    apply([&](GraphDiffView& d) { d.labels.push_back({ElementKind::Edge, edge, {""}}); });
    EXPECT_EQ(_scene.labelCount(), 3u);

    // Hiding the mesh hides its labels; showing it shows them again.
    MeshPropertiesUpdate hide;
    hide.visible = false;
    ASSERT_FALSE(_world.setMeshProperties(kCube, hide).has_value());
    _sync.update(_world);
    EXPECT_FALSE(_scene.findLabel({1})->visible);
    hide.visible = true;
    ASSERT_FALSE(_world.setMeshProperties(kCube, hide).has_value());
    _sync.update(_world);
    EXPECT_TRUE(_scene.findLabel({1})->visible);

    // Removing vertex 0 removes its label and the label of its face, which goes with it.
    apply([&](GraphDiffView& d) { d.removedVertices = moved; });
    EXPECT_EQ(_scene.labelCount(), 1u);
    EXPECT_NE(_scene.findLabel({5}), nullptr);
    ASSERT_FALSE(_world.destroyEntity(EntityKey::mesh(kCube)).has_value());
    _sync.update(_world);
    EXPECT_EQ(_scene.labelCount(), 0u);
}

TEST_F(SceneSyncGlTest, TransparencyAndShadingModesChooseTheDrawing) {
    addCube(_world, kCube);
    auto styleWith = [&](MeshPropertiesUpdate update) {
        EXPECT_FALSE(_world.setMeshProperties(kCube, update).has_value());
        _sync.update(_world);
        return _sync.renderMesh(kCube)->style;
    };
    using Order = render::TransparencyOrder;
    MeshPropertiesUpdate half;
    half.opacity = 0.5f;
    // Without a mode a closed surface blends its back faces first.
    EXPECT_EQ(styleWith(half).transparencyOrder, Order::BackThenFront);
    EXPECT_FLOAT_EQ(styleWith(half).transparency, 0.5f);
    const std::pair<TransparencyMode, Order> modes[] = {
        {TransparencyMode::Opaque, Order::BackThenFront},
        {TransparencyMode::BackFront, Order::BackThenFront},
        {TransparencyMode::Sorted, Order::SortedTriangles},
        {TransparencyMode::DepthPeeling, Order::DepthPeeling},
    };
    for (const auto& [mode, order] : modes) {
        MeshPropertiesUpdate update;
        update.transparency = mode;
        EXPECT_EQ(styleWith(update).transparencyOrder, order) << int(mode);
    }
    const std::pair<ShadingMode, render::FaceShading> shadings[] = {
        {ShadingMode::Default, render::FaceShading::Lit},
        {ShadingMode::Flat, render::FaceShading::Lit},
        {ShadingMode::Smooth, render::FaceShading::Lit},
        {ShadingMode::Lambert, render::FaceShading::Lit},
        {ShadingMode::BlinnPhong, render::FaceShading::BlinnPhong},
        {ShadingMode::CookTorrance, render::FaceShading::CookTorrance},
        {ShadingMode::Unlit, render::FaceShading::Unlit},
    };
    for (const auto& [mode, shading] : shadings) {
        MeshPropertiesUpdate update;
        update.shading = mode;
        const render::RenderMeshStyle style = styleWith(update);
        EXPECT_EQ(style.shading, shading) << int(mode);
        EXPECT_EQ(style.smoothNormals, mode == ShadingMode::Smooth) << int(mode);
    }
    // An open surface has no back to draw first: slot order, unless asked otherwise.
    MeshPropertiesUpdate byDefault;
    byDefault.transparency = TransparencyMode::Default;
    styleWith(byDefault);
    const std::uint32_t face[] = {0};
    GraphDiffView diff;
    diff.removedFaces = face;
    ASSERT_FALSE(_world.applyGraphDiff(kCube, diff).has_value());
    EXPECT_EQ(styleWith({}).transparencyOrder, Order::SlotOrder);
    MeshPropertiesUpdate backFront;
    backFront.transparency = TransparencyMode::BackFront;
    EXPECT_EQ(styleWith(backFront).transparencyOrder, Order::BackThenFront);
}

TEST_F(SceneSyncGlTest, DestroyAndRecreateUnderTheSameKey) {
    const render::RgbaImage empty = draw();
    addCube(_world, kCube);
    _sync.update(_world);
    ASSERT_FALSE(_world.destroyEntity(EntityKey::mesh(kCube)).has_value());
    SceneSyncStats stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesDestroyed, 1u);
    EXPECT_EQ(_scene.meshCount(), 0u);
    EXPECT_EQ(differing(empty, draw()), 0);

    addCube(_world, kCube);
    _sync.update(_world);
    ASSERT_FALSE(_world.destroyEntity(EntityKey::mesh(kCube)).has_value());
    addCube(_world, kCube);  // gone and back between two updates
    stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesFullyRead, 1u);
    EXPECT_EQ(_scene.meshCount(), 1u);
    EXPECT_GT(differing(empty, draw()), 200);

    // After the GL objects went away (context loss), invalidate re-reads everything.
    _scene.releaseGl();
    _sync.invalidate();
    stats = _sync.update(_world);
    EXPECT_EQ(stats.meshesCreated, 1u);
    EXPECT_GT(differing(empty, draw()), 200);
}

TEST_F(SceneSyncGlTest, HiddenEdgesAndVerticesLeaveTheGpu) {
    MeshPropertiesUpdate facesOnly;
    facesOnly.renderMode = kRenderFaces;
    addCube(_world, kCube);
    ASSERT_FALSE(_world.setMeshProperties(kCube, facesOnly).has_value());
    _sync.update(_world);
    const render::RgbaImage faces = draw();
    const render::RenderMesh* mesh = _sync.renderMesh(kCube);
    ASSERT_NE(mesh, nullptr);
    // Positions 8 x 12, triangles 12 x (12 + 4); no edges, no vertex colors or sizes.
    EXPECT_EQ(mesh->stats().gpuBytes, 8u * 12u + 12u * 16u);
    EXPECT_EQ(mesh->edgeCount(), 0u);
    EXPECT_FALSE(mesh->hasVertexAttributes());

    MeshPropertiesUpdate all;
    all.renderMode = kRenderAll;
    ASSERT_FALSE(_world.setMeshProperties(kCube, all).has_value());
    _sync.update(_world);
    const render::RgbaImage everything = draw();
    EXPECT_EQ(mesh->edgeCount(), 12u);
    EXPECT_TRUE(mesh->hasVertexAttributes());
    EXPECT_EQ(mesh->stats().gpuBytes, 8u * 20u + 12u * 16u + 12u * 12u);  // no own widths
    EXPECT_GT(differing(faces, everything), 50);  // edges and vertex discs appeared

    ASSERT_FALSE(_world.setMeshProperties(kCube, facesOnly).has_value());
    _sync.update(_world);
    EXPECT_EQ(differing(faces, draw()), 0);
    EXPECT_EQ(mesh->stats().gpuBytes, 8u * 12u + 12u * 16u);
}

TEST_F(SceneSyncGlTest, EachEdgeHasItsOwnWidthAndOneChangeUploadsOnlyIt) {
    MeshPropertiesUpdate wire;
    wire.renderMode = kRenderEdges;
    wire.defaultEdgeWidth = 1.0f;
    addCube(_world, kCube);
    ASSERT_FALSE(_world.setMeshProperties(kCube, wire).has_value());
    _sync.update(_world);
    const render::RgbaImage thin = draw();
    const render::RenderMesh* mesh = _sync.renderMesh(kCube);
    ASSERT_NE(mesh, nullptr);
    // While every edge has the default width, the GPU keeps no widths.
    EXPECT_FALSE(mesh->hasEdgeWidths());
    EXPECT_EQ(mesh->stats().gpuBytes, 8u * 12u + 12u * 16u + 12u * 12u);

    // The first own width brings every edge's width (4 bytes each).
    const std::uint32_t edge[] = {0};
    const float width[] = {9.0f};
    GraphDiffView widen;
    widen.sizes.push_back({ElementKind::Edge, std::span(edge), std::span(width)});
    ASSERT_FALSE(_world.applyGraphDiff(kCube, widen).has_value());
    _sync.update(_world);
    const render::RgbaImage wide = draw();
    EXPECT_TRUE(mesh->hasEdgeWidths());
    EXPECT_EQ(mesh->stats().gpuBytes, 8u * 12u + 12u * 16u + 12u * 16u);
    EXPECT_GT(differing(thin, wide), 40);

    // Another edge's width: exactly its 4 bytes.
    const std::uint64_t before = mesh->stats().uploadedBytes;
    const std::uint32_t other[] = {5};
    widen.sizes[0].ids = std::span(other);
    ASSERT_FALSE(_world.applyGraphDiff(kCube, widen).has_value());
    _sync.update(_world);
    const render::RgbaImage twoWide = draw();
    EXPECT_EQ(mesh->stats().uploadedBytes - before, sizeof(float));
    EXPECT_GT(differing(wide, twoWide), 20);

    // A new default width reaches every edge without its own width, and only those.
    wire.defaultEdgeWidth = 4.0f;
    ASSERT_FALSE(_world.setMeshProperties(kCube, wire).has_value());
    _sync.update(_world);
    const render::RgbaImage thicker = draw();
    EXPECT_GT(differing(wide, thicker), 100);
    wire.defaultEdgeWidth = 9.0f;
    ASSERT_FALSE(_world.setMeshProperties(kCube, wire).has_value());
    _sync.update(_world);
    const render::RgbaImage allWide = draw();
    EXPECT_GT(differing(thicker, allWide), 100);
}

TEST_F(SceneSyncGlTest, ElementStyleAndHiddenLinesChooseTheDrawing) {
    addCube(_world, kCube);
    _sync.update(_world);
    const render::RenderMesh* mesh = _sync.renderMesh(kCube);
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->style.elements, render::ElementStyle::Billboards);
    EXPECT_FALSE(mesh->style.hiddenLines);
    const render::RgbaImage billboards = draw();

    MeshPropertiesUpdate impostors;
    impostors.elementStyle = ElementStyle::Impostors;
    impostors.defaultVertexSize = 0.2f;  // world units now
    impostors.defaultEdgeWidth = 0.05f;
    ASSERT_FALSE(_world.setMeshProperties(kCube, impostors).has_value());
    _sync.update(_world);
    EXPECT_EQ(mesh->style.elements, render::ElementStyle::Impostors);
    const render::RgbaImage spheres = draw();
    EXPECT_GT(differing(billboards, spheres), 200);

    MeshPropertiesUpdate lines;
    lines.elementStyle = ElementStyle::Lines;
    lines.hiddenLines = true;
    ASSERT_FALSE(_world.setMeshProperties(kCube, lines).has_value());
    _sync.update(_world);
    EXPECT_EQ(mesh->style.elements, render::ElementStyle::Lines);
    EXPECT_TRUE(mesh->style.hiddenLines);
    EXPECT_FLOAT_EQ(mesh->style.edgeWidthPx, 0.05f);
    EXPECT_FLOAT_EQ(mesh->style.vertexSizePx, 0.2f);
}

TEST_F(SceneSyncGlTest, VertexSizeIsTheDiameterOfItsDisc) {
    ASSERT_FALSE(_world.createMesh(kCube, MeshPropertiesUpdate{}).has_value());
    const double position[] = {0.0, 0.0, 0.0};
    const std::uint32_t vertex[] = {0};
    const float size[] = {12.0f};
    GraphDiffView diff;
    diff.reset = true;
    diff.addedVertices.positions = position;
    diff.sizes.push_back({ElementKind::Vertex, std::span(vertex), std::span(size)});
    ASSERT_FALSE(_world.applyGraphDiff(kCube, diff).has_value());
    _sync.update(_world);
    const render::RgbaImage image = draw();
    int row = 0;
    for (int x = 0; x < image.width; ++x) {
        const std::uint8_t* p = image.pixel(x, image.height / 2);
        row += p[0] + p[1] + p[2] < 300 ? 1 : 0;
    }
    EXPECT_GE(row, 11);
    EXPECT_LE(row, 13);
}

}  // namespace
}  // namespace nb::viewer::scene
