// How vertices and edges are drawn: per-edge widths, the element styles (lines,
// billboards, lit depth-correct impostors) and dashed hidden lines.
#include "gl_test_context.h"
#include "image_compare.h"
#include "test_scenes.h"
#include "viewer/render/offscreen_renderer.h"

namespace nb::viewer::render {
namespace {

constexpr Rgba8 kEdgeColor{20, 20, 20, 255};
constexpr glm::ivec2 kImagePx{128, 128};

int brightness(const RgbaImage& image, int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return int(p[0]) + int(p[1]) + int(p[2]);
}

// Whether (x, y) shows the background gradient, which is the same along a row; column 1
// must be background.
bool isBackground(const RgbaImage& image, int x, int y) {
    return std::abs(brightness(image, x, y) - brightness(image, 1, y)) <= 3;
}

// Pixels of rows [rowBegin, rowEnd) whose color is near `color`.
long long pixelsNear(const RgbaImage& image, Rgba8 color, int rowBegin, int rowEnd) {
    long long count = 0;
    for (int y = rowBegin; y < rowEnd; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (std::abs(p[0] - color.r) + std::abs(p[1] - color.g) + std::abs(p[2] - color.b) <
                30) {
                ++count;
            }
        }
    }
    return count;
}

class ElementStyleGlTest : public testing::GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        std::string error;
        ASSERT_TRUE(_renderer.initialize(error)) << error;
        // Looking down -z at the origin from 3 units away.
        _camera.setLookAt({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f});
    }
    void TearDown() override {
        _scene.releaseGl();
        _renderer.releaseGl();
        GlTest::TearDown();
    }
    RgbaImage render() {
        std::string error;
        auto image = renderImage(_renderer, _scene, testing::frameFor(_camera, kImagePx), kImagePx,
                                 {}, error);
        EXPECT_TRUE(image.has_value()) << error;
        return image.value_or(RgbaImage{});
    }
    // Two horizontal edges, the upper one `upperWidth` wide, the lower one `lowerWidth`.
    RenderMesh& twoEdges(float upperWidth, float lowerWidth) {
        RenderMesh& mesh = _scene.mesh({1});
        const std::vector<glm::vec3> positions = {
            {-0.6f, 0.3f, 0.0f}, {0.6f, 0.3f, 0.0f}, {-0.6f, -0.3f, 0.0f}, {0.6f, -0.3f, 0.0f}};
        mesh.resizeVertices(4);
        mesh.writeVertexPositions(0, positions);
        mesh.writeVertexColors(0, std::vector<Rgba8>(4, Rgba8{200, 20, 20, 255}));
        mesh.writeVertexSizes(0, std::vector<float>(4, 0.0f));
        mesh.resizeEdges(2);
        mesh.writeEdges(0, std::vector<glm::uvec2>{{0, 1}, {2, 3}});
        mesh.writeEdgeColors(0, std::vector<Rgba8>(2, kEdgeColor));
        mesh.writeEdgeWidths(0, std::vector<float>{upperWidth, lowerWidth});
        return mesh;
    }
    // One vertex at `center`, drawn as a sphere of `diameter` world units.
    RenderMesh& sphere(RenderMeshId id, glm::vec3 center, float diameter, Rgba8 color) {
        RenderMesh& mesh = _scene.mesh(id);
        mesh.resizeVertices(1);
        mesh.writeVertexPositions(0, std::vector<glm::vec3>{center});
        mesh.writeVertexColors(0, std::vector<Rgba8>{color});
        mesh.writeVertexSizes(0, std::vector<float>{diameter});
        mesh.style.elements = ElementStyle::Impostors;
        return mesh;
    }
    // A square facing the eye at depth z, 2 units wide, without edges and vertices.
    void square(RenderMeshId id, float z, Rgba8 color) {
        RenderMesh& mesh = _scene.mesh(id);
        testing::fillPolygonMesh(mesh, {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}},
                                 {{0, 1, 2, 3}}, {color}, kEdgeColor, color, 0.0f);
        mesh.style.showEdges = false;
        mesh.style.showVertices = false;
        mesh.style.shading = FaceShading::Unlit;
    }

    Renderer _renderer;
    RenderScene _scene;
    input::Camera _camera;
};

TEST_F(ElementStyleGlTest, EachEdgeIsDrawnAsWideAsItsOwnWidth) {
    twoEdges(2.0f, 8.0f);
    const RgbaImage image = render();
    const long long upper = pixelsNear(image, kEdgeColor, 0, kImagePx.y / 2);
    const long long lower = pixelsNear(image, kEdgeColor, kImagePx.y / 2, kImagePx.y);
    EXPECT_GT(upper, 50);
    EXPECT_GT(lower, 3 * upper) << upper << " vs " << lower;
    // The edge is 8 pixels wide: the column through the middle crosses 7 to 9 of them.
    int column = 0;
    for (int y = kImagePx.y / 2; y < kImagePx.y; ++y) {
        column += brightness(image, kImagePx.x / 2, y) < 150 ? 1 : 0;
    }
    EXPECT_GE(column, 7);
    EXPECT_LE(column, 9);
}

TEST_F(ElementStyleGlTest, OneEdgeWidthChangeUploadsOnlyThatEdge) {
    RenderMesh& mesh = twoEdges(2.0f, 2.0f);
    const RgbaImage thin = render();
    const std::uint64_t before = mesh.stats().uploadedBytes;
    mesh.writeEdgeWidths(1, std::vector<float>{6.0f});
    const RgbaImage wide = render();
    EXPECT_EQ(mesh.stats().uploadedBytes - before, sizeof(float));
    EXPECT_GT(pixelsNear(wide, kEdgeColor, kImagePx.y / 2, kImagePx.y),
              2 * pixelsNear(thin, kEdgeColor, kImagePx.y / 2, kImagePx.y));
}

TEST_F(ElementStyleGlTest, EdgesWithoutWidthsAreAsWideAsTheStyleSays) {
    RenderMesh& mesh = twoEdges(2.0f, 8.0f);
    const RgbaImage own = render();
    mesh.resizeEdges(2, false);  // slots and colors stay, the widths go
    EXPECT_FALSE(mesh.hasEdgeWidths());
    mesh.style.edgeWidthPx = 8.0f;
    const RgbaImage uniform = render();
    EXPECT_EQ(mesh.stats().gpuBytes, 4u * 20u + 2u * 12u);
    const long long upper = pixelsNear(uniform, kEdgeColor, 0, kImagePx.y / 2);
    const long long lower = pixelsNear(uniform, kEdgeColor, kImagePx.y / 2, kImagePx.y);
    EXPECT_NEAR(double(upper) / double(lower), 1.0, 0.1) << upper << " vs " << lower;
    EXPECT_NEAR(double(lower), double(pixelsNear(own, kEdgeColor, kImagePx.y / 2, kImagePx.y)),
                0.1 * double(lower));
    // Cylinders too.
    mesh.style.elements = ElementStyle::Impostors;
    mesh.style.edgeWidthPx = 0.2f;
    mesh.style.showVertices = false;
    const RgbaImage cylinders = render();
    EXPECT_GT(testing::compareImages(cylinders, uniform, {}).differingPixels, 100);
    EXPECT_FALSE(isBackground(cylinders, kImagePx.x / 2, kImagePx.y / 2 - 18));  // upper edge
}

TEST_F(ElementStyleGlTest, LinesDrawEveryEdgeAndVertexAlike) {
    RenderMesh& mesh = twoEdges(2.0f, 8.0f);
    mesh.style.elements = ElementStyle::Lines;
    mesh.style.edgeWidthPx = 3.0f;
    mesh.style.showVertices = false;
    const RgbaImage image = render();
    const long long upper = pixelsNear(image, kEdgeColor, 0, kImagePx.y / 2);
    const long long lower = pixelsNear(image, kEdgeColor, kImagePx.y / 2, kImagePx.y);
    EXPECT_GT(upper, 100);
    EXPECT_NEAR(double(lower) / double(upper), 1.0, 0.1) << upper << " vs " << lower;

    // Vertices: squares of the one size, although their own sizes are 0.
    mesh.style.showEdges = false;
    mesh.style.showVertices = true;
    mesh.style.vertexSizePx = 6.0f;
    const long long squares = pixelsNear(render(), Rgba8{200, 20, 20, 255}, 0, kImagePx.y);
    EXPECT_GE(squares, 4 * 30);  // 4 squares of 6 x 6 pixels
    EXPECT_LE(squares, 4 * 42);
}

TEST_F(ElementStyleGlTest, BillboardVertexDiscIsAsWideAsItsSize) {
    RenderMesh& mesh = _scene.mesh({1});
    mesh.resizeVertices(1);
    mesh.writeVertexPositions(0, std::vector<glm::vec3>{glm::vec3(0.0f)});
    mesh.writeVertexColors(0, std::vector<Rgba8>{Rgba8{200, 20, 20, 255}});
    mesh.writeVertexSizes(0, std::vector<float>{12.0f});
    const RgbaImage image = render();
    int row = 0;
    for (int x = 0; x < kImagePx.x; ++x) {
        row += brightness(image, x, kImagePx.y / 2) < 400 ? 1 : 0;
    }
    EXPECT_GE(row, 11);
    EXPECT_LE(row, 13);
}

TEST_F(ElementStyleGlTest, ImpostorSphereIsLitAndRound) {
    sphere({1}, glm::vec3(0.0f), 1.0f, {200, 200, 200, 255});
    const RgbaImage image = render();
    const int cx = kImagePx.x / 2;
    const int cy = kImagePx.y / 2;
    // The sphere's radius on screen: where the middle row turns to background.
    int radius = 0;
    while (cx + radius < kImagePx.x && !isBackground(image, cx + radius, cy)) {
        ++radius;
    }
    ASSERT_GT(radius, 10);
    ASSERT_LT(radius, kImagePx.x / 2 - 2);
    // The middle faces the eye (and the lights); the rim is seen edge-on: darker.
    int rim = 0;
    const int inner = radius * 9 / 10;
    for (auto [dx, dy] : {std::pair{inner, 0}, {-inner, 0}, {0, inner}, {0, -inner}}) {
        rim += brightness(image, cx + dx, cy + dy);
    }
    EXPECT_GT(brightness(image, cx, cy), rim / 4 + 60) << rim / 4;
    // Round: a pixel just inside the diagonal at radius is background.
    const int diagonal = int(radius * 0.8f);
    EXPECT_TRUE(isBackground(image, cx + diagonal, cy + diagonal));
}

TEST_F(ElementStyleGlTest, ImpostorSphereHasTheDepthOfItsSurface) {
    // A sphere of radius 0.25 centred 0.2 behind a square: only its cap within 0.15 of the
    // centre line sticks out in front. A flat billboard would be all in or all out.
    constexpr Rgba8 kSquare{40, 90, 220, 255};
    square({1}, 0.0f, kSquare);
    sphere({2}, {0.0f, 0.0f, -0.2f}, 0.5f, {230, 230, 230, 255});
    const RgbaImage image = render();
    const int cx = kImagePx.x / 2;
    const int cy = kImagePx.y / 2;
    auto isSquareIn = [&](const RgbaImage& shown, int x, int y) {
        const std::uint8_t* p = shown.pixel(x, y);
        return std::abs(p[0] - kSquare.r) < 10 && std::abs(p[1] - kSquare.g) < 10 &&
               std::abs(p[2] - kSquare.b) < 10;
    };
    auto isSquare = [&](int x, int y) { return isSquareIn(image, x, y); };
    EXPECT_FALSE(isSquare(cx, cy));  // the cap in front
    // The sphere's outline at radius 0.25 lies around 14 pixels from the middle (3 units
    // away, 40 degrees field of view): at 11 pixels the sphere is behind the square.
    EXPECT_TRUE(isSquare(cx + 11, cy));
    EXPECT_TRUE(isSquare(cx, cy + 11));

    // And the sphere hides what is behind it: a square behind the sphere's centre.
    _scene.destroyMesh({1});
    square({3}, -0.3f, kSquare);
    const RgbaImage front = render();
    EXPECT_FALSE(isSquareIn(front, cx + 8, cy));  // the sphere
    EXPECT_TRUE(isSquareIn(front, cx + 30, cy));  // the square around it
}

TEST_F(ElementStyleGlTest, ImpostorCylinderHasItsDiameterInWorldUnits) {
    RenderMesh& mesh = twoEdges(0.1f, 0.3f);
    mesh.style.elements = ElementStyle::Impostors;
    mesh.style.showVertices = false;
    const RgbaImage image = render();
    auto columnRun = [&](int yBegin, int yEnd) {
        int run = 0;
        for (int y = yBegin; y < yEnd; ++y) {
            run += isBackground(image, kImagePx.x / 2, y) ? 0 : 1;
        }
        return run;
    };
    // 1 world unit at 3 units' distance with 40 degrees: 128 / (2 * 3 * tan 20°) = 58.6 px.
    const int upper = columnRun(0, kImagePx.y / 2);
    const int lower = columnRun(kImagePx.y / 2, kImagePx.y);
    EXPECT_NEAR(upper, 0.1 * 58.6, 2.0);
    EXPECT_NEAR(lower, 0.3 * 58.6, 2.0);
}

TEST_F(ElementStyleGlTest, HiddenLinesAreDashedBehindFacesOnlyWhenAsked) {
    // A cube seen straight from the front: its front face covers 20 to 108 pixels, its
    // back edges (at 35 and 93) and side edges lie behind it.
    _camera.setLookAt({0.0f, 0.0f, 2.5f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f});
    RenderMesh& cube = _scene.mesh({1});
    testing::fillCube(cube);
    cube.style.showVertices = false;
    cube.style.shading = FaceShading::Unlit;
    const RgbaImage plain = render();
    cube.style.hiddenLines = true;
    const RgbaImage hidden = render();
    // Inside the front face (well away from its outline) only hidden lines may be dark.
    auto darkInside = [&](const RgbaImage& image) {
        long long count = 0;
        for (int y = 26; y < kImagePx.y - 26; ++y) {
            for (int x = 26; x < kImagePx.x - 26; ++x) {
                count += brightness(image, x, y) < 150 ? 1 : 0;
            }
        }
        return count;
    };
    EXPECT_EQ(darkInside(plain), 0);
    const long long dashed = darkInside(hidden);
    EXPECT_GT(dashed, 40);
    // Dashed: the same edges drawn solid (no faces in front) cover clearly more.
    cube.style.showFaces = false;
    cube.style.hiddenLines = false;
    const long long solid = darkInside(render());
    EXPECT_LT(double(dashed), 0.75 * double(solid)) << dashed << " of " << solid;
}

}  // namespace
}  // namespace nb::viewer::render
