// Golden images rendered headless (EGL surfaceless, llvmpipe) and compared with a
// tolerance. New or changed images: review build/<preset>/render-output/*.png, then run
// tests/render/accept_goldens.sh.
#include "gl_test_context.h"
#include "golden_image.h"
#include "test_scenes.h"
#include "viewer/render/offscreen_renderer.h"

#include <filesystem>

namespace nb::viewer::render {
namespace {

using testing::expectMatchesGolden;

class RenderGoldenGlTest : public testing::GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        std::string error;
        ASSERT_TRUE(_renderer.initialize(error)) << error;
    }
    void TearDown() override {
        _scene.releaseGl();
        _renderer.releaseGl();
        GlTest::TearDown();
    }

    RgbaImage render(const input::Camera& camera, glm::ivec2 sizePx) {
        std::string error;
        auto image =
            renderImage(_renderer, _scene, testing::frameFor(camera, sizePx), sizePx, {}, error);
        EXPECT_TRUE(image.has_value()) << error;
        return image.value_or(RgbaImage{});
    }

    Renderer _renderer;
    RenderScene _scene;
};

TEST_F(RenderGoldenGlTest, CubePerspective) {
    testing::fillCube(_scene.mesh({1}));
    input::Camera camera;
    input::Bounds bounds;
    bounds.add(glm::vec3(-0.5f));
    bounds.add(glm::vec3(0.5f));
    camera.frame(bounds, 4.0f / 3.0f);
    expectMatchesGolden(render(camera, {160, 120}), "cube_perspective");
}

TEST_F(RenderGoldenGlTest, CubeTopOrthographic) {
    testing::fillCube(_scene.mesh({1}));
    input::Camera camera;
    camera.setStandardView(input::StandardView::Top);
    camera.setOrthographic(true);
    camera.setLookAt(camera.target() + glm::vec3(0, 0, 3), camera.target(), {0, 1, 0});
    expectMatchesGolden(render(camera, {120, 120}), "cube_top_orthographic");
}

TEST_F(RenderGoldenGlTest, ElementStylesAndHiddenLines) {
    // Left to right: lines (one width), billboards with wider edges where the edge number
    // is even and dashed hidden lines, impostors (world units).
    const float offsets[] = {-1.5f, 0.0f, 1.5f};
    const ElementStyle styles[] = {ElementStyle::Lines, ElementStyle::Billboards,
                                   ElementStyle::Impostors};
    for (int i = 0; i < 3; ++i) {
        RenderMesh& cube = _scene.mesh({std::uint64_t(i + 1)});
        testing::fillCube(cube);
        cube.style.elements = styles[i];
        cube.style.worldFromLocal = glm::translate(glm::mat4(1.0f), {offsets[i], 0.0f, 0.0f});
    }
    RenderMesh& lines = *_scene.findMesh({1});
    lines.style.edgeWidthPx = 2.0f;
    lines.style.vertexSizePx = 5.0f;
    RenderMesh& billboards = *_scene.findMesh({2});
    std::vector<float> widths(billboards.edgeCount());
    for (std::size_t e = 0; e < widths.size(); ++e) {
        widths[e] = e % 2 == 0 ? 4.0f : 1.0f;
    }
    billboards.writeEdgeWidths(0, widths);
    billboards.style.hiddenLines = true;
    RenderMesh& impostors = *_scene.findMesh({3});
    testing::setEdgeWidths(impostors, 0.08f);
    impostors.writeVertexSizes(0, std::vector<float>(impostors.vertexCount(), 0.2f));
    input::Camera camera;
    camera.setLookAt({1.0f, 1.6f, 3.6f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0});
    expectMatchesGolden(render(camera, {360, 160}), "element_styles_hidden_lines");
}

TEST_F(RenderGoldenGlTest, RenderModesTransformsAndTransparency) {
    RenderMesh& faces = _scene.mesh({1});
    testing::fillCube(faces);
    faces.style.showEdges = false;
    faces.style.showVertices = false;
    faces.style.worldFromLocal = glm::translate(glm::mat4(1.0f), {-1.2f, 0.0f, 0.0f});
    RenderMesh& wire = _scene.mesh({2});
    testing::fillCube(wire);
    wire.style.showFaces = false;
    testing::setEdgeWidths(wire, 3.0f);
    wire.style.worldFromLocal =
        glm::scale(glm::translate(glm::mat4(1.0f), {1.2f, 0, 0}), glm::vec3(1.2f));
    RenderMesh& glass = _scene.mesh({3});
    testing::fillPentagon(glass);
    glass.style.transparency = 0.5f;
    glass.style.shading = FaceShading::Unlit;
    glass.style.worldFromLocal = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {1, 0, 0});
    input::Camera camera;
    camera.setStandardView(input::StandardView::Front);
    camera.setLookAt({0.0f, -6.0f, 1.5f}, {0.0f, 0.0f, 0.0f}, {0, 0, 1});
    expectMatchesGolden(render(camera, {200, 120}), "modes_transforms_transparency");
}

TEST_F(RenderGoldenGlTest, EmptySceneIsTheGradient) {
    const RgbaImage image = render(input::Camera{}, {32, 64});
    ASSERT_EQ(image.width, 32);
    const Background background;
    // Top row near the top color, bottom row near the bottom color, monotonic between.
    EXPECT_NEAR(image.pixel(0, 0)[0], background.top.r * 255.0f, 3.0f);
    EXPECT_NEAR(image.pixel(0, 63)[0], background.bottom.r * 255.0f, 3.0f);
    for (int y = 1; y < 64; ++y) {
        EXPECT_LE(image.pixel(5, y)[0], image.pixel(5, y - 1)[0]) << y;
    }
}

}  // namespace
}  // namespace nb::viewer::render
