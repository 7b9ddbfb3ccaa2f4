// Renderer behaviour that needs GL but no golden image: incremental uploads, tiling,
// hidden elements, destruction, errors.
#include "gl_test_context.h"
#include "image_compare.h"
#include "test_scenes.h"
#include "viewer/render/frame_timing.h"
#include "viewer/render/offscreen_renderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstring>

namespace nb::viewer::render {
namespace {

class RendererGlTest : public testing::GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        std::string error;
        ASSERT_TRUE(_renderer.initialize(error)) << error;
        _camera.frame(cubeBounds(), 1.0f);
    }
    void TearDown() override {
        _scene.releaseGl();
        _renderer.releaseGl();
        GlTest::TearDown();
    }
    static input::Bounds cubeBounds() {
        input::Bounds bounds;
        bounds.add(glm::vec3(-0.5f));
        bounds.add(glm::vec3(0.5f));
        return bounds;
    }
    RgbaImage render(glm::ivec2 sizePx, OffscreenOptions options = {}) {
        std::string error;
        auto image = renderImage(_renderer, _scene, testing::frameFor(_camera, sizePx), sizePx,
                                 options, error);
        EXPECT_TRUE(image.has_value()) << error;
        return image.value_or(RgbaImage{});
    }
    static long long pixelsDifferentFrom(const RgbaImage& a, const RgbaImage& b) {
        return testing::compareImages(a, b, {}).differingPixels;
    }

    Renderer _renderer;
    RenderScene _scene;
    input::Camera _camera;
};

TEST_F(RendererGlTest, OneVertexMoveUploadsOnlyThatVertex) {
    // A rebuild would show as thousands of bytes; the move as exactly one position.
    RenderMesh& mesh = _scene.mesh({7});
    constexpr std::uint32_t kSide = 40;
    std::vector<glm::vec3> positions;
    for (std::uint32_t y = 0; y < kSide; ++y) {
        for (std::uint32_t x = 0; x < kSide; ++x) {
            positions.emplace_back(float(x) / kSide - 0.5f, float(y) / kSide - 0.5f, 0.0f);
        }
    }
    std::vector<glm::uvec3> triangles;
    for (std::uint32_t y = 0; y + 1 < kSide; ++y) {
        for (std::uint32_t x = 0; x + 1 < kSide; ++x) {
            const std::uint32_t v = y * kSide + x;
            triangles.emplace_back(v, v + 1, v + kSide + 1);
            triangles.emplace_back(v, v + kSide + 1, v + kSide);
        }
    }
    mesh.resizeVertices(static_cast<std::uint32_t>(positions.size()));
    mesh.writeVertexPositions(0, positions);
    mesh.writeVertexColors(0, std::vector<Rgba8>(positions.size(), Rgba8{}));
    mesh.writeVertexSizes(0, std::vector<float>(positions.size(), 0.0f));
    mesh.resizeTriangles(static_cast<std::uint32_t>(triangles.size()));
    mesh.writeTriangles(0, triangles);
    mesh.writeTriangleColors(0, std::vector<Rgba8>(triangles.size(), Rgba8{200, 200, 200, 255}));
    const RgbaImage before = render({96, 96});
    const RenderMeshStats afterFirst = mesh.stats();
    EXPECT_GE(afterFirst.uploadedBytes, positions.size() * 20 + triangles.size() * 16);

    // Lift the vertex in the middle of the grid towards the camera.
    const std::uint32_t middle = kSide / 2 * kSide + kSide / 2;
    const glm::vec3 lifted = positions[middle] + glm::vec3(0.0f, 0.0f, 0.5f);
    mesh.writeVertexPositions(middle, {&lifted, 1});
    const RgbaImage after = render({96, 96});
    const RenderMeshStats afterMove = mesh.stats();
    EXPECT_EQ(afterMove.uploadedBytes - afterFirst.uploadedBytes, sizeof(glm::vec3));
    EXPECT_EQ(afterMove.subDataCalls - afterFirst.subDataCalls, 1u);
    EXPECT_EQ(afterMove.gpuBytes, afterFirst.gpuBytes);
    EXPECT_GT(pixelsDifferentFrom(before, after), 0) << "the moved vertex changed nothing";

    // Recoloring one face uploads its 4 bytes.
    const Rgba8 red{255, 0, 0, 255};
    mesh.writeTriangleColors(10, {&red, 1});
    render({96, 96});
    EXPECT_EQ(mesh.stats().uploadedBytes - afterMove.uploadedBytes, sizeof(Rgba8));
}

TEST_F(RendererGlTest, GpuBytesPerTriangleAreCompact) {
    // A closed triangle mesh has V = T/2 + 2 and E = 3T/2; the layout costs
    // 20 B per vertex, 16 B per triangle and 16 B per edge: 50 B per triangle.
    RenderMesh& mesh = _scene.mesh({1});
    constexpr std::uint32_t kTriangles = 20000;
    mesh.resizeVertices(kTriangles / 2 + 2);
    mesh.resizeTriangles(kTriangles);
    mesh.resizeEdges(kTriangles * 3 / 2);
    _scene.prepareGpu();
    const double perTriangle = double(mesh.stats().gpuBytes) / kTriangles;
    EXPECT_LE(perTriangle, 50.1);
    EXPECT_GE(perTriangle, 49.9);
}

TEST_F(RendererGlTest, GrowingKeepsEarlierData) {
    RenderMesh& mesh = _scene.mesh({1});
    testing::fillCube(mesh);
    const RgbaImage cube = render({64, 64});
    // Grow every array without rewriting the old slots: old content must survive the
    // reallocation (GPU-side copy).
    mesh.resizeVertices(mesh.vertexCount() + 1000);
    mesh.resizeTriangles(mesh.triangleCount() + 1000);
    mesh.resizeEdges(mesh.edgeCount() + 1000);
    const std::vector<Rgba8> hidden(1000, Rgba8{0, 0, 0, 0});
    mesh.writeTriangleColors(12, hidden);
    mesh.writeEdgeColors(12, hidden);
    mesh.writeVertexColors(8, hidden);
    mesh.writeTriangles(12, std::vector<glm::uvec3>(1000, glm::uvec3(0)));
    mesh.writeEdges(12, std::vector<glm::uvec2>(1000, glm::uvec2(0)));
    mesh.writeEdgeWidths(12, std::vector<float>(1000, 0.0f));
    mesh.writeVertexPositions(8, std::vector<glm::vec3>(1000, glm::vec3(0)));
    mesh.writeVertexSizes(8, std::vector<float>(1000, 0.0f));
    EXPECT_EQ(pixelsDifferentFrom(cube, render({64, 64})), 0);
}

TEST_F(RendererGlTest, TiledImageMatchesSingleTile) {
    testing::fillCube(_scene.mesh({1}));
    const RgbaImage whole = render({203, 157});
    OffscreenOptions tiled;
    tiled.maxTilePx = 64;  // 4 x 3 tiles, partial ones at the right and top
    const RgbaImage stitched = render({203, 157}, tiled);
    const auto comparison = testing::compareImages(stitched, whole, {});
    EXPECT_TRUE(comparison.sameSize);
    // Sub-frustum rasterization may round a few edge pixels differently.
    EXPECT_LE(comparison.differingFraction, 0.002) << comparison.differingPixels;
}

TEST_F(RendererGlTest, ScreenshotLargerThanAnyWindow) {
    testing::fillCube(_scene.mesh({1}));
    OffscreenOptions options;
    options.maxTilePx = 2048;  // forces 2 x 2 tiles
    const RgbaImage image = render({4000, 3000}, options);
    ASSERT_EQ(image.width, 4000);
    ASSERT_EQ(image.height, 3000);
    // The cube sits in the middle; the corners are background, continuous across tiles.
    const std::uint8_t* center = image.pixel(2000, 1500);
    const std::uint8_t* corner = image.pixel(5, 5);
    EXPECT_NE(std::vector<int>(center, center + 3), std::vector<int>(corner, corner + 3));
    EXPECT_NEAR(image.pixel(2047, 100)[1], image.pixel(2048, 100)[1], 1);
    EXPECT_NEAR(image.pixel(100, 1499)[1], image.pixel(100, 1500)[1], 2);
}

TEST_F(RendererGlTest, HiddenAndDestroyedMeshesDrawNothing) {
    const RgbaImage empty = render({64, 64});
    RenderMesh& mesh = _scene.mesh({1});
    testing::fillCube(mesh);
    EXPECT_GT(pixelsDifferentFrom(empty, render({64, 64})), 100);
    mesh.style.visible = false;
    EXPECT_EQ(pixelsDifferentFrom(empty, render({64, 64})), 0);
    mesh.style.visible = true;
    // Alpha 0 hides single elements.
    mesh.writeTriangleColors(0, std::vector<Rgba8>(mesh.triangleCount(), Rgba8{0, 0, 0, 0}));
    mesh.writeEdgeColors(0, std::vector<Rgba8>(mesh.edgeCount(), Rgba8{0, 0, 0, 0}));
    mesh.writeVertexColors(0, std::vector<Rgba8>(mesh.vertexCount(), Rgba8{0, 0, 0, 0}));
    EXPECT_EQ(pixelsDifferentFrom(empty, render({64, 64})), 0);
    testing::fillCube(mesh);
    EXPECT_GT(pixelsDifferentFrom(empty, render({64, 64})), 100);
    _scene.destroyMesh({1});
    EXPECT_EQ(pixelsDifferentFrom(empty, render({64, 64})), 0);
    EXPECT_EQ(_scene.meshCount(), 0u);
}

TEST_F(RendererGlTest, BothSidesOfAFaceAreLitAlike) {
    const RgbaImage empty = render({64, 64});
    RenderMesh& mesh = _scene.mesh({1});
    mesh.style.showEdges = mesh.style.showVertices = false;
    const std::vector<glm::vec3> corners{
        {-0.4f, -0.4f, 0.1f}, {0.4f, -0.3f, -0.1f}, {0.3f, 0.4f, 0.0f}, {-0.4f, 0.3f, 0.2f}};
    mesh.resizeVertices(4, false);
    mesh.writeVertexPositions(0, corners);
    mesh.resizeTriangles(2);
    mesh.writeTriangleColors(0, std::vector<Rgba8>(2, Rgba8{200, 120, 60, 255}));
    for (bool orthographic : {false, true}) {
        _camera.setOrthographic(orthographic);
        mesh.writeTriangles(0, std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}});
        const RgbaImage front = render({64, 64});
        EXPECT_GT(pixelsDifferentFrom(empty, front), 100) << orthographic;
        mesh.writeTriangles(0, std::vector<glm::uvec3>{{0, 2, 1}, {0, 3, 2}});
        EXPECT_EQ(pixelsDifferentFrom(front, render({64, 64})), 0) << orthographic;
    }
}

TEST_F(RendererGlTest, CullingSkipsTheInsideOnlyWhileTheMeshIsBeyondTheNearPlane) {
    const RgbaImage empty = render({64, 64});
    RenderMesh& mesh = _scene.mesh({1});
    mesh.style.showEdges = mesh.style.showVertices = false;
    mesh.resizeVertices(3, false);
    mesh.writeVertexPositions(
        0, std::vector<glm::vec3>{{-0.4f, -0.4f, 0.0f}, {0.4f, -0.4f, 0.0f}, {0.0f, 0.4f, 0.0f}});
    mesh.resizeTriangles(1);
    mesh.writeTriangleColors(0, std::vector<Rgba8>{{200, 120, 60, 255}});
    auto drawn = [&](glm::uvec3 corners, FaceCulling culling) {
        mesh.writeTriangles(0, std::vector<glm::uvec3>{corners});
        mesh.style.culling = culling;
        return pixelsDifferentFrom(empty, render({64, 64})) > 100;
    };
    const glm::uvec3 one{0, 1, 2}, other{0, 2, 1};
    for (bool orthographic : {false, true}) {
        _camera.setOrthographic(orthographic);
        ASSERT_TRUE(drawn(one, FaceCulling::None) && drawn(other, FaceCulling::None));
        // Exactly one winding faces the eye; each culling mode keeps the matching one.
        const bool oneIsCcw = drawn(one, FaceCulling::BackOfCcw);
        EXPECT_NE(oneIsCcw, drawn(other, FaceCulling::BackOfCcw)) << orthographic;
        EXPECT_EQ(!oneIsCcw, drawn(one, FaceCulling::BackOfCw)) << orthographic;
        EXPECT_EQ(oneIsCcw, drawn(other, FaceCulling::BackOfCw)) << orthographic;
        // A mirror turns the winding on screen around, and the renderer with it.
        mesh.style.worldFromLocal = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
        EXPECT_EQ(oneIsCcw, drawn(one, FaceCulling::BackOfCcw)) << orthographic;
        EXPECT_NE(oneIsCcw, drawn(other, FaceCulling::BackOfCcw)) << orthographic;
        mesh.style.worldFromLocal = glm::mat4(1.0f);
        // Transparent meshes show both sides.
        mesh.style.transparency = 0.5f;
        EXPECT_TRUE(drawn(one, FaceCulling::BackOfCcw) && drawn(other, FaceCulling::BackOfCcw));
        mesh.style.transparency = 0.0f;
        if (orthographic) {
            continue;
        }
        // A mesh reaching behind the eye (here one unused vertex) may be seen from inside.
        mesh.resizeVertices(4, false);
        mesh.writeVertexPositions(3, std::vector<glm::vec3>{2.0f * _camera.eye()});
        EXPECT_TRUE(drawn(one, FaceCulling::BackOfCcw) && drawn(other, FaceCulling::BackOfCcw));
        mesh.resizeVertices(3, false);
        mesh.clearPositionBounds();
        mesh.writeVertexPositions(
            0,
            std::vector<glm::vec3>{{-0.4f, -0.4f, 0.0f}, {0.4f, -0.4f, 0.0f}, {0.0f, 0.4f, 0.0f}});
    }
}

TEST_F(RendererGlTest, ClosedMeshLooksTheSameCulledAndWithOneOrThreeValuesPerTexel) {
    RenderMesh& mesh = _scene.mesh({1});
    testing::fillCube(mesh);  // counter-clockwise seen from outside
    _camera.orbit(0.5f, 0.4f);
    mesh.style.culling = FaceCulling::None;
    const RgbaImage both = render({96, 96});
    mesh.style.culling = FaceCulling::BackOfCcw;
    EXPECT_EQ(pixelsDifferentFrom(both, render({96, 96})), 0);
    mesh.style.culling = FaceCulling::BackOfCw;  // the wrong inside: the far faces show
    EXPECT_GT(pixelsDifferentFrom(both, render({96, 96})), 100);

    mesh.style.culling = FaceCulling::None;
    std::string error;
    ASSERT_TRUE(_renderer.initialize(error, false)) << error;
    EXPECT_FALSE(_renderer.usesXyzTexels());
    EXPECT_EQ(pixelsDifferentFrom(both, render({96, 96})), 0);
}

// A red 8 x 4 label image, and where world points land in an image of a frame.
RenderLabel redLabel() {
    RenderLabel label;
    label.image.width = 8;
    label.image.height = 4;
    label.image.pixels.assign(8 * 4 * 4, 255);
    label.color = {1.0f, 0.0f, 0.0f, 1.0f};
    return label;
}
glm::ivec2 pixelOf(const FrameParams& frame, glm::ivec2 sizePx, glm::vec3 world) {
    const glm::vec4 clip = frame.clipFromView * frame.viewFromWorld * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return glm::ivec2(int((ndc.x * 0.5f + 0.5f) * sizePx.x), int((0.5f - ndc.y * 0.5f) * sizePx.y));
}
bool isRed(const std::uint8_t* p) {
    return p[0] > 200 && p[1] < 40 && p[2] < 40;
}

TEST_F(RendererGlTest, LabelsFaceTheCameraAndHideBehindMeshes) {
    constexpr glm::ivec2 kSize{96, 96};
    const FrameParams frame = testing::frameFor(_camera, kSize);
    const glm::mat4 worldFromView = glm::inverse(frame.viewFromWorld);
    const glm::vec3 towardsEye = glm::normalize(glm::vec3(worldFromView[3]));
    RenderLabel label = redLabel();
    label.height = 0.2f;
    // The label centred on `centre` (world): its anchor is its lower-left corner, and its
    // sides run along the view's axes.
    auto labelAround = [&](glm::vec3 centre) {
        const glm::vec4 inView = frame.viewFromWorld * glm::vec4(centre, 1.0f);
        label.anchor = glm::vec3(worldFromView * (inView - glm::vec4(0.2f, 0.1f, 0.0f, 0.0f)));
        return label;
    };
    auto pixelOf = [&](glm::vec3 world) { return render::pixelOf(frame, kSize, world); };

    const RgbaImage empty = render(kSize);
    _scene.setLabel({1}, labelAround(glm::vec3(0.0f)));
    const RgbaImage alone = render(kSize);
    const glm::ivec2 centre = pixelOf(glm::vec3(0.0f));
    EXPECT_TRUE(isRed(alone.pixel(centre.x, centre.y)));
    // 0.4 x 0.2 world units: a few pixels beside the centre is still the label, the corners
    // of the image are not.
    EXPECT_TRUE(isRed(alone.pixel(centre.x + 3, centre.y + 1)));
    EXPECT_EQ(pixelsDifferentFrom(alone, empty) > 20, true);
    EXPECT_EQ(std::memcmp(alone.pixel(1, 1), empty.pixel(1, 1), 4), 0);

    testing::fillCube(_scene.mesh({2}));
    const glm::vec3 front = towardsEye * 1.0f;  // outside the cube, between it and the eye
    _scene.setLabel({1}, labelAround(front));
    const RgbaImage inFront = render(kSize);
    const glm::ivec2 frontPixel = pixelOf(front);
    EXPECT_TRUE(isRed(inFront.pixel(frontPixel.x, frontPixel.y)));
    const glm::vec3 behind = -towardsEye * 1.0f;
    _scene.setLabel({1}, labelAround(behind));
    const RgbaImage hidden = render(kSize);
    const glm::ivec2 behindPixel = pixelOf(behind);
    EXPECT_FALSE(isRed(hidden.pixel(behindPixel.x, behindPixel.y)));

    _scene.destroyLabel({1});
    EXPECT_EQ(_scene.labelCount(), 0u);
    _scene.mesh({2});
    const RgbaImage cubeOnly = render(kSize);
    EXPECT_EQ(pixelsDifferentFrom(cubeOnly, hidden), 0);
}

TEST_F(RendererGlTest, PixelSizedLabelsKeepTheirSizeAndShowOnTheirOwnSurface) {
    constexpr glm::ivec2 kSize{128, 128};
    const FrameParams frame = testing::frameFor(_camera, kSize);
    const glm::mat4 worldFromView = glm::inverse(frame.viewFromWorld);
    const glm::vec3 towardsEye = glm::normalize(glm::vec3(worldFromView[3]));
    RenderLabel label = redLabel();
    label.heightPx = 10.0f;  // 20 x 10 pixels, its lower-left corner on the anchor
    auto pixelOf = [&](glm::vec3 world) { return render::pixelOf(frame, kSize, world); };
    auto redPixels = [&](const RgbaImage& image) {
        long long count = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                count += isRed(image.pixel(x, y));
        return count;
    };

    // Near and far, the label covers the same 20 x 10 pixels.
    label.anchor = towardsEye * 0.5f;
    _scene.setLabel({1}, label);
    const long long nearCount = redPixels(render(kSize));
    label.anchor = -towardsEye * 1.5f;
    _scene.setLabel({1}, label);
    const long long farCount = redPixels(render(kSize));
    EXPECT_NEAR(double(nearCount), 200.0, 30.0);
    EXPECT_NEAR(double(farCount), double(nearCount), 4.0);

    // On the middle of the cube's face that looks most towards the eye, the label shows
    // over the face it lies on; behind the cube, the cube hides it.
    testing::fillCube(_scene.mesh({2}));
    int axis = 0;
    for (int i = 1; i < 3; ++i)
        axis = std::abs(towardsEye[i]) > std::abs(towardsEye[axis]) ? i : axis;
    glm::vec3 onFace(0.0f);
    onFace[axis] = towardsEye[axis] > 0.0f ? 0.5f : -0.5f;
    label.anchor = onFace;
    _scene.setLabel({1}, label);
    const RgbaImage onSurface = render(kSize);
    const glm::ivec2 anchorPixel = pixelOf(onFace);
    EXPECT_TRUE(isRed(onSurface.pixel(anchorPixel.x + 3, anchorPixel.y - 3)));
    EXPECT_GT(redPixels(onSurface), 150);
    OffscreenOptions multisampled;  // as in the window and in screenshots
    multisampled.samples = 4;
    EXPECT_GT(redPixels(render(kSize, multisampled)), 150);
    label.anchor = -onFace;
    _scene.setLabel({1}, label);
    EXPECT_EQ(redPixels(render(kSize)), 0);
    // On a vertex drawn as a disc (pulled in front of the faces), the label shows; on the
    // corner farthest from the eye, hidden by the cube, it does not.
    _scene.mesh({2}).style.showVertices = true;
    const glm::vec3 nearest = glm::sign(towardsEye) * 0.5f;
    label.anchor = nearest;
    _scene.setLabel({1}, label);
    EXPECT_GT(redPixels(render(kSize, multisampled)), 150);
    label.anchor = -nearest;
    _scene.setLabel({1}, label);
    EXPECT_EQ(redPixels(render(kSize, multisampled)), 0);

    // A hidden label is not drawn; shown again, it is, without a new image.
    label.anchor = onFace;
    _scene.setLabel({1}, label);
    _scene.placeLabel({1}, onFace, false);
    EXPECT_EQ(redPixels(render(kSize)), 0);
    _scene.placeLabel({1}, onFace, true);
    EXPECT_GT(redPixels(render(kSize)), 150);
}

TEST_F(RendererGlTest, BadImageSizesAreRefused) {
    std::string error;
    const FrameParams params = testing::frameFor(_camera, {10, 10});
    EXPECT_FALSE(renderImage(_renderer, _scene, params, {0, 10}, {}, error).has_value());
    EXPECT_NE(error.find("not positive"), std::string::npos) << error;
    EXPECT_FALSE(renderImage(_renderer, _scene, params, {100000, 100000}, {}, error).has_value());
    EXPECT_NE(error.find("exceeds"), std::string::npos) << error;
}

TEST_F(RendererGlTest, FrameTimingOfRendererAndBaseline) {
    testing::fillCube(_scene.mesh({1}));
    FrameParams params = testing::frameFor(_camera, {64, 64});
    std::string error;
    const std::optional<FrameTiming> timing =
        measureFrameTimeSecs(_renderer, _scene, params, 3, error);
    ASSERT_TRUE(timing.has_value()) << error;
    EXPECT_EQ(timing->frames, 3);
    EXPECT_GT(timing->minSecs, 0.0);
    EXPECT_LE(timing->minSecs, timing->meanSecs);

    const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const std::vector<glm::uvec3> triangles = {{0, 1, 2}};
    BareTriangleBaseline baseline;
    EXPECT_FALSE(baseline.measureFrameTimeSecs(glm::mat4(1.0f), {64, 64}, 3, error).has_value());
    ASSERT_TRUE(baseline.initialize(positions, triangles, error)) << error;
    const std::optional<FrameTiming> bare =
        baseline.measureFrameTimeSecs(glm::mat4(1.0f), {64, 64}, 3, error);
    ASSERT_TRUE(bare.has_value()) << error;
    EXPECT_EQ(bare->frames, 3);
    EXPECT_GT(bare->minSecs, 0.0);
    baseline.releaseGl();
}

// A frame that cannot be drawn is no measurement: no timing (never a time of zero), and
// the reason, which the benchmark reports as "not measured: <reason>".
TEST_F(RendererGlTest, FrameTimingWithoutAFramebufferMeasuresNothing) {
    testing::fillCube(_scene.mesh({1}));
    FrameParams params = testing::frameFor(_camera, {64, 64});
    params.viewportPx = {0, 0};
    std::string error;
    EXPECT_FALSE(measureFrameTimeSecs(_renderer, _scene, params, 3, error).has_value());
    EXPECT_NE(error.find("framebuffer"), std::string::npos) << error;

    BareTriangleBaseline baseline;
    ASSERT_TRUE(baseline.initialize(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                                    std::vector<glm::uvec3>{{0, 1, 2}}, error))
        << error;
    error.clear();
    EXPECT_FALSE(baseline.measureFrameTimeSecs(glm::mat4(1.0f), {0, 0}, 3, error).has_value());
    EXPECT_NE(error.find("framebuffer"), std::string::npos) << error;
    baseline.releaseGl();
}

// Pixels of `image` that are clearly of one primary colour (0 red, 1 green, 2 blue).
long long primaryPixels(const RgbaImage& image, int channel) {
    long long n = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            const int others = std::max(p[(channel + 1) % 3], p[(channel + 2) % 3]);
            n += p[channel] > 150 && others < 110 ? 1 : 0;
        }
    }
    return n;
}

TEST_F(RendererGlTest, GridAndAxesAreDrawnOnlyWhenAskedFor) {
    const glm::ivec2 size{128, 96};
    std::string error;
    FrameParams params = testing::frameFor(_camera, size);
    const auto plain = renderImage(_renderer, _scene, params, size, {}, error);
    ASSERT_TRUE(plain) << error;
    // The default frame has no grid: nothing red, green or blue on the grey background.
    EXPECT_EQ(primaryPixels(*plain, 0), 0);
    EXPECT_EQ(primaryPixels(*plain, 2), 0);

    params.grid = gridFor(1.0f, 2);  // z up: the grid in the xy-plane, the z axis upright
    EXPECT_TRUE(params.grid.visible);
    EXPECT_EQ(params.grid.spacing, 1.0f);
    const auto grid = renderImage(_renderer, _scene, params, size, {}, error);
    ASSERT_TRUE(grid) << error;
    EXPECT_GT(pixelsDifferentFrom(*plain, *grid), 200);
    EXPECT_GT(primaryPixels(*grid, 0), 10);  // the x axis
    EXPECT_GT(primaryPixels(*grid, 1), 10);  // the y axis
    EXPECT_GT(primaryPixels(*grid, 2), 10);  // the z axis

    // The spacing follows the content: a power of ten, enough lines to cover it.
    EXPECT_EQ(gridFor(37.0f, 2).spacing, 10.0f);
    EXPECT_EQ(gridFor(37.0f, 2).halfLines, 5);
    EXPECT_FLOAT_EQ(gridFor(0.3f, 1).spacing, 0.1f);
    EXPECT_EQ(gridFor(0.0f, 1).spacing, 1.0f);
}

}  // namespace
}  // namespace nb::viewer::render
