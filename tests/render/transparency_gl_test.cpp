// Transparent meshes blend back to front whatever the scene's or the triangles' order, and
// the specular shading models add a highlight to Lambert, each its own: checked at pixels
// whose colour is computed by hand from the blending and lighting equations.
#include "gl_test_context.h"
#include "image_compare.h"
#include "test_scenes.h"
#include "viewer/render/offscreen_renderer.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace nb::viewer::render {
namespace {

constexpr int kSizePx = 64;
constexpr float kOpacity = 0.5f;
const Rgba8 kRed{220, 40, 40, 255};
const Rgba8 kBlue{40, 60, 220, 255};

glm::vec3 rgb(Rgba8 c) {
    return glm::vec3(c.r, c.g, c.b);
}

// An axis-aligned square at depth z facing +z, two triangles, faces only, unlit.
void appendSquare(std::vector<glm::vec3>& positions, std::vector<glm::uvec3>& triangles, float z,
                  float half) {
    const auto first = static_cast<std::uint32_t>(positions.size());
    for (glm::vec2 corner :
         {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        positions.emplace_back(half * corner, z);
    }
    triangles.emplace_back(first, first + 1, first + 2);
    triangles.emplace_back(first, first + 2, first + 3);
}

void fillFacesOnly(RenderMesh& mesh, const std::vector<glm::vec3>& positions,
                   const std::vector<glm::uvec3>& triangles, const std::vector<Rgba8>& colors) {
    mesh.style.showEdges = mesh.style.showVertices = false;
    mesh.resizeVertices(static_cast<std::uint32_t>(positions.size()), false);
    mesh.writeVertexPositions(0, positions);
    mesh.resizeTriangles(static_cast<std::uint32_t>(triangles.size()));
    mesh.writeTriangles(0, triangles);
    mesh.writeTriangleColors(0, colors);
}

void fillSquare(RenderMesh& mesh, float z, Rgba8 color) {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    appendSquare(positions, triangles, z, 0.6f);
    fillFacesOnly(mesh, positions, triangles, {color, color});
    mesh.style.shading = FaceShading::Unlit;
    mesh.style.transparency = 1.0f - kOpacity;
}

class TransparencyGlTest : public testing::GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        std::string error;
        ASSERT_TRUE(_renderer.initialize(error)) << error;
        _background = render(lookingFrom(3.0f));
    }
    void TearDown() override {
        _scene.releaseGl();
        _renderer.releaseGl();
        GlTest::TearDown();
    }
    // Perspective, from (0, 0, eyeZ) towards the origin.
    static FrameParams lookingFrom(float eyeZ) {
        FrameParams params;
        params.viewFromWorld = glm::lookAt(glm::vec3(0, 0, eyeZ), glm::vec3(0), glm::vec3(0, 1, 0));
        params.clipFromView = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 20.0f);
        return params;
    }
    RgbaImage render(const FrameParams& params, OffscreenOptions options = {}) {
        std::string error;
        auto image = renderImage(_renderer, _scene, params, {kSizePx, kSizePx}, options, error);
        EXPECT_TRUE(image.has_value()) << error;
        return image.value_or(RgbaImage{});
    }
    static glm::vec3 rgbAt(const RgbaImage& image, int x, int y) {
        const std::uint8_t* p = image.pixel(x, y);
        return glm::vec3(p[0], p[1], p[2]);
    }
    // `near` over `far` over the background, at the centre pixel.
    glm::vec3 overBlend(Rgba8 nearColor, Rgba8 farColor) const {
        const glm::vec3 behind = rgbAt(_background, kSizePx / 2, kSizePx / 2);
        const glm::vec3 far = kOpacity * rgb(farColor) + (1.0f - kOpacity) * behind;
        return kOpacity * rgb(nearColor) + (1.0f - kOpacity) * far;
    }
    static void expectNear(glm::vec3 actual, glm::vec3 expected, const char* what) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(actual[c], expected[c], 3.0f) << what << " channel " << c;
        }
    }
    static bool sameImage(const RgbaImage& a, const RgbaImage& b) {
        return testing::compareImages(a, b, {2, 0.0}).passes({2, 0.0});
    }

    Renderer _renderer;
    RenderScene _scene;
    RgbaImage _background;
};

TEST_F(TransparencyGlTest, MeshesBlendBackToFrontWhateverTheSceneOrder) {
    constexpr int kMid = kSizePx / 2;
    fillSquare(_scene.mesh({1}), 0.3f, kRed);
    fillSquare(_scene.mesh({2}), -0.3f, kBlue);
    const RgbaImage nearFirst = render(lookingFrom(3.0f));
    expectNear(rgbAt(nearFirst, kMid, kMid), overBlend(kRed, kBlue), "red in front");
    // Seen from behind, blue is in front.
    expectNear(rgbAt(render(lookingFrom(-3.0f)), kMid, kMid), overBlend(kBlue, kRed),
               "blue in front");

    _scene.clear();
    fillSquare(_scene.mesh({1}), -0.3f, kBlue);
    fillSquare(_scene.mesh({2}), 0.3f, kRed);
    const RgbaImage farFirst = render(lookingFrom(3.0f));
    EXPECT_TRUE(sameImage(nearFirst, farFirst));
    expectNear(rgbAt(farFirst, kMid, kMid), overBlend(kRed, kBlue), "red in front, swapped");
}

TEST_F(TransparencyGlTest, ClosedCubeBlendsItsBackFacesFirst) {
    RenderMesh& cube = _scene.mesh({1});
    testing::fillCube(cube);  // face 0 at z = -0.5 is red, face 1 at z = +0.5 green
    cube.style.showEdges = cube.style.showVertices = false;
    cube.style.shading = FaceShading::Unlit;
    cube.style.transparency = 1.0f - kOpacity;
    cube.style.transparencyOrder = TransparencyOrder::BackThenFront;
    const Rgba8 red{220, 60, 60, 255};
    const Rgba8 green{60, 180, 80, 255};
    constexpr int kMid = kSizePx / 2;
    // Slot order draws red first: right from +z only. Back then front is right from both
    // sides, with a known outside or the counter-clockwise convention, and mirrored.
    const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
    for (FaceCulling culling : {FaceCulling::BackOfCcw, FaceCulling::None}) {
        for (const glm::mat4& worldFromLocal : {glm::mat4(1.0f), mirror}) {
            cube.style.culling = culling;
            cube.style.worldFromLocal = worldFromLocal;
            expectNear(rgbAt(render(lookingFrom(3.0f)), kMid, kMid), overBlend(green, red),
                       "from +z");
            expectNear(rgbAt(render(lookingFrom(-3.0f)), kMid, kMid), overBlend(red, green),
                       "from -z");
        }
    }
    // An inside-out cube (clockwise seen from outside) says so, and is drawn alike.
    cube.style.worldFromLocal = glm::mat4(1.0f);
    cube.style.culling = FaceCulling::BackOfCw;
    std::vector<glm::uvec3> flipped;
    const std::vector<std::vector<std::uint32_t>> faces = {
        {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    for (const auto& face : faces) {
        appendFanTriangles(std::vector<std::uint32_t>(face.rbegin(), face.rend()), flipped);
    }
    cube.writeTriangles(0, flipped);
    expectNear(rgbAt(render(lookingFrom(-3.0f)), kMid, kMid), overBlend(red, green),
               "inside out, from -z");
}

TEST_F(TransparencyGlTest, SortedTrianglesIgnoreTheirSlotOrder) {
    // One mesh, two squares: the triangle order inside the mesh decides.
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    appendSquare(positions, triangles, -0.3f, 0.6f);
    appendSquare(positions, triangles, 0.3f, 0.6f);
    const std::vector<Rgba8> farFirstColors{kBlue, kBlue, kRed, kRed};
    RenderMesh& mesh = _scene.mesh({1});
    fillFacesOnly(mesh, positions, triangles, farFirstColors);
    mesh.style.shading = FaceShading::Unlit;
    mesh.style.transparency = 1.0f - kOpacity;
    std::vector<glm::uvec3> reversed(triangles.rbegin(), triangles.rend());
    std::vector<Rgba8> reversedColors(farFirstColors.rbegin(), farFirstColors.rend());
    constexpr int kMid = kSizePx / 2;

    // In slot order only one of the two orders is right: the test can tell them apart.
    const RgbaImage slotFarFirst = render(lookingFrom(3.0f));
    mesh.writeTriangles(0, reversed);
    mesh.writeTriangleColors(0, reversedColors);
    ASSERT_FALSE(sameImage(slotFarFirst, render(lookingFrom(3.0f))));

    mesh.style.transparencyOrder = TransparencyOrder::SortedTriangles;
    const RgbaImage sortedNearFirst = render(lookingFrom(3.0f));
    EXPECT_TRUE(sameImage(slotFarFirst, sortedNearFirst));
    expectNear(rgbAt(sortedNearFirst, kMid, kMid), overBlend(kRed, kBlue), "near first");
    expectNear(rgbAt(render(lookingFrom(-3.0f)), kMid, kMid), overBlend(kBlue, kRed),
               "from behind");
    mesh.writeTriangles(0, triangles);
    mesh.writeTriangleColors(0, farFirstColors);
    EXPECT_TRUE(sameImage(slotFarFirst, render(lookingFrom(3.0f))));

    // A frame whose view did not turn sorts nothing; a sideways move does not turn it.
    const std::uint64_t sorts = mesh.triangleSortCount();
    render(lookingFrom(3.0f));
    FrameParams moved = lookingFrom(3.0f);
    moved.viewFromWorld = glm::translate(moved.viewFromWorld, glm::vec3(0.2f, 0.1f, 0.0f));
    render(moved);
    EXPECT_EQ(mesh.triangleSortCount(), sorts);
    // Back to slot order, the sort and its memory go.
    const std::uint64_t sortedBytes = mesh.stats().gpuBytes;
    mesh.style.transparencyOrder = TransparencyOrder::SlotOrder;
    render(lookingFrom(3.0f));
    EXPECT_EQ(mesh.triangleSortCount(), 0u);
    EXPECT_EQ(mesh.stats().gpuBytes, sortedBytes - triangles.size() * sizeof(std::uint32_t));
}

// Two squares that cut through each other along x = 0, tilted in x: z = slope * x, over an
// opaque square in the plane z = 0. Red is in front for x > 0, blue for x < 0.
void appendTilted(std::vector<glm::vec3>& positions, std::vector<glm::uvec3>& triangles,
                  float slope, float xFrom, float xTo) {
    const auto first = static_cast<std::uint32_t>(positions.size());
    for (glm::vec2 corner : {glm::vec2(xFrom, -0.6f), glm::vec2(xTo, -0.6f), glm::vec2(xTo, 0.6f),
                             glm::vec2(xFrom, 0.6f)}) {
        positions.emplace_back(corner, slope * corner.x);
    }
    triangles.emplace_back(first, first + 1, first + 2);
    triangles.emplace_back(first, first + 2, first + 3);
}

TEST_F(TransparencyGlTest, DepthPeelingIsExactWhereSortingCannotBe) {
    auto fillOpaque = [&](RenderMesh& mesh) {
        std::vector<glm::vec3> positions;
        std::vector<glm::uvec3> triangles;
        appendSquare(positions, triangles, 0.0f, 0.3f);
        fillFacesOnly(mesh, positions, triangles, std::vector<Rgba8>(2, {40, 200, 60, 255}));
        mesh.style.shading = FaceShading::Unlit;
    };
    auto fillTransparent = [&](RenderMesh& mesh, float slope, Rgba8 color, float xFrom, float xTo) {
        std::vector<glm::vec3> positions;
        std::vector<glm::uvec3> triangles;
        appendTilted(positions, triangles, slope, xFrom, xTo);
        fillFacesOnly(mesh, positions, triangles, {color, color});
        mesh.style.shading = FaceShading::Unlit;
        mesh.style.transparency = 1.0f - kOpacity;
    };
    // The reference: each square cut in two at the intersection. No half overlaps another
    // in depth where they overlap on screen, so blending meshes back to front is exact.
    fillOpaque(_scene.mesh({1}));
    fillTransparent(_scene.mesh({2}), 0.5f, kRed, -0.6f, 0.0f);
    fillTransparent(_scene.mesh({3}), 0.5f, kRed, 0.0f, 0.6f);
    fillTransparent(_scene.mesh({4}), -0.5f, kBlue, -0.6f, 0.0f);
    fillTransparent(_scene.mesh({5}), -0.5f, kBlue, 0.0f, 0.6f);
    OffscreenOptions multisampled;
    multisampled.samples = 4;
    const RgbaImage exact = render(lookingFrom(3.0f));
    const RgbaImage exactMultisampled = render(lookingFrom(3.0f), multisampled);

    // The same squares whole, in one mesh: no order of their triangles is right everywhere.
    _scene.clear();
    fillOpaque(_scene.mesh({1}));
    RenderMesh& crossing = _scene.mesh({2});
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    appendTilted(positions, triangles, 0.5f, -0.6f, 0.6f);
    appendTilted(positions, triangles, -0.5f, -0.6f, 0.6f);
    fillFacesOnly(crossing, positions, triangles, {kRed, kRed, kBlue, kBlue});
    crossing.style.shading = FaceShading::Unlit;
    crossing.style.transparency = 1.0f - kOpacity;
    crossing.style.transparencyOrder = TransparencyOrder::SortedTriangles;
    const auto sortedDiff = testing::compareImages(render(lookingFrom(3.0f)), exact, {});
    EXPECT_GT(sortedDiff.differingFraction, 0.03) << "sorting got this right: a weak test";

    crossing.style.transparencyOrder = TransparencyOrder::DepthPeeling;
    const std::uint64_t sorts = crossing.triangleSortCount();
    // The intersection line may round a pixel either way.
    const testing::ImageTolerance lineTolerance{4, 0.005};
    const RgbaImage peeledImage = render(lookingFrom(3.0f));
    const auto peeled = testing::compareImages(peeledImage, exact, lineTolerance);
    EXPECT_TRUE(peeled.passes(lineTolerance)) << peeled.differingPixels << " pixels differ";
    // Into a multisampled frame the layers are single-sampled: only silhouettes differ.
    const testing::ImageTolerance silhouettes{6, 0.06};
    const auto peeledMs = testing::compareImages(render(lookingFrom(3.0f), multisampled),
                                                 exactMultisampled, silhouettes);
    EXPECT_TRUE(peeledMs.passes(silhouettes)) << peeledMs.differingPixels << " pixels differ";
    // Peeling sorts nothing.
    EXPECT_EQ(crossing.triangleSortCount(), sorts);
}

// One light from the right of the eye, 20 degrees off the view axis, over a square that
// fills a 90-degree view at distance 1: the mirror direction, where Blinn-Phong's half
// vector meets the normal, is at x = tan(20 degrees) in normalized device coordinates.
class FaceShadingGlTest : public TransparencyGlTest {
protected:
    static FrameParams litFromTheSide() {
        FrameParams params;
        params.clipFromView = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 10.0f);
        const float angle = glm::radians(20.0f);
        params.lighting.directionsInView = {glm::vec3(std::sin(angle), 0.0f, std::cos(angle)),
                                            glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)};
        params.lighting.colors = {glm::vec3(0.8f), glm::vec3(0.0f), glm::vec3(0.0f)};
        params.lighting.ambient = glm::vec3(0.1f);
        return params;
    }
    glm::vec3 shadedAt(FaceShading shading, int x) {
        _scene.mesh({1}).style.shading = shading;
        return rgbAt(render(litFromTheSide()), x, kSizePx / 2);
    }
    static int columnOfNdc(float ndcX) { return static_cast<int>((ndcX + 1.0f) * 0.5f * kSizePx); }
    // A flat square of one colour at z = -1, facing the eye, wider than the view.
    void fillWall(Rgba8 color) {
        std::vector<glm::vec3> positions;
        std::vector<glm::uvec3> triangles;
        appendSquare(positions, triangles, -1.0f, 2.0f);
        fillFacesOnly(_scene.mesh({1}), positions, triangles, {color, color});
    }
};

TEST_F(FaceShadingGlTest, SpecularModelsAddAHighlightToLambertOnlyWhereItIs) {
    const Rgba8 grey{180, 180, 180, 255};
    fillWall(grey);
    const int highlight = columnOfNdc(std::tan(glm::radians(20.0f)));
    const int away = columnOfNdc(-0.8f);
    const glm::vec3 lambertAtHighlight = shadedAt(FaceShading::Lit, highlight);
    const glm::vec3 lambertAway = shadedAt(FaceShading::Lit, away);
    // The flat face is lit alike everywhere: ambient plus the light's cosine.
    EXPECT_NEAR(lambertAway.r, 180.0f * (0.1f + 0.8f * std::cos(glm::radians(20.0f))), 2.0f);
    EXPECT_NEAR(lambertAtHighlight.r, lambertAway.r, 1.0f);
    for (FaceShading model : {FaceShading::BlinnPhong, FaceShading::CookTorrance}) {
        const glm::vec3 atHighlight = shadedAt(model, highlight);
        EXPECT_GT(atHighlight.r, lambertAtHighlight.r + 40.0f) << int(model);
        EXPECT_GT(atHighlight.r, shadedAt(model, highlight - 12).r + 10.0f) << "a spot";
        expectNear(shadedAt(model, away), lambertAway, "away from the highlight");
    }
    // Unlit ignores the lights.
    expectNear(shadedAt(FaceShading::Unlit, highlight), rgb(grey), "unlit");
}

// The highlight each model should add at a pixel of the centre row, from its equations
// (the constants of faces.frag): the flat square of litFromTheSide() at z = -1, seen from
// the origin, normal +z, the one light of colour 0.8. In 8-bit units of the red channel.
float expectedHighlight(FaceShading model, int x, int y) {
    const glm::vec3 pixelInView((x + 0.5f) / (kSizePx / 2) - 1.0f,
                                (kSizePx - y - 0.5f) / (kSizePx / 2) - 1.0f, -1.0f);
    const glm::vec3 v = glm::normalize(-pixelInView);
    const float angle = glm::radians(20.0f);
    const glm::vec3 l(std::sin(angle), 0.0f, std::cos(angle));
    const glm::vec3 h = glm::normalize(l + v);
    const float nh = std::max(h.z, 0.0f);
    const float nv = std::max(v.z, 1e-4f);
    const float nl = l.z;
    float amount = 0.0f;
    if (model == FaceShading::BlinnPhong) {
        amount = 0.6f * std::pow(nh, 64.0f);
    } else {
        // GGX distribution, Smith-Schlick shadowing, Schlick's Fresnel (F0 = 0.04).
        const float roughness = 0.3f;
        const float alpha2 = std::pow(roughness, 4.0f);
        const float d = nh * nh * (alpha2 - 1.0f) + 1.0f;
        const float distribution = alpha2 / (glm::pi<float>() * d * d);
        const float k = (roughness + 1.0f) * (roughness + 1.0f) / 8.0f;
        const float shadowing = nl / (nl * (1.0f - k) + k) * nv / (nv * (1.0f - k) + k);
        const float fresnel = 0.04f + 0.96f * std::pow(1.0f - std::max(glm::dot(h, v), 0.0f), 5.0f);
        amount = distribution * shadowing * fresnel / (4.0f * nv);
    }
    return 255.0f * 0.8f * amount;
}

// Each model draws its own highlight: Blinn-Phong's is broad and high, Cook-Torrance's
// GGX lobe narrow with long tails. The whole row, less Lambert, follows the model's own
// equation, so one model drawn in place of the other (or a changed constant) fails.
TEST_F(FaceShadingGlTest, EachSpecularModelDrawsItsOwnHighlightProfile) {
    fillWall({60, 60, 60, 255});  // dark enough that no highlight saturates a channel
    constexpr int kRow = kSizePx / 2;
    _scene.mesh({1}).style.shading = FaceShading::Lit;
    const RgbaImage lambert = render(litFromTheSide());
    float largestGap = 0.0f;
    for (int x = 0; x < kSizePx; ++x) {
        largestGap =
            std::max(largestGap, std::abs(expectedHighlight(FaceShading::BlinnPhong, x, kRow) -
                                          expectedHighlight(FaceShading::CookTorrance, x, kRow)));
    }
    ASSERT_GT(largestGap, 30.0f) << "the two profiles must be told apart";
    for (FaceShading model : {FaceShading::BlinnPhong, FaceShading::CookTorrance}) {
        _scene.mesh({1}).style.shading = model;
        const RgbaImage shaded = render(litFromTheSide());
        float worst = 0.0f, worstAdded = 0.0f;
        int worstColumn = 0;
        for (int x = 0; x < kSizePx; ++x) {
            const float added = rgbAt(shaded, x, kRow).r - rgbAt(lambert, x, kRow).r;
            const float off = std::abs(added - expectedHighlight(model, x, kRow));
            if (off > worst) {
                worst = off;
                worstAdded = added;
                worstColumn = x;
            }
        }
        // Two roundings to 8 bits, and the GPU's own float arithmetic.
        EXPECT_LE(worst, 2.5f) << (model == FaceShading::BlinnPhong ? "Blinn-Phong"
                                                                    : "Cook-Torrance")
                               << " added " << worstAdded << " at column " << worstColumn
                               << ", its equation " << expectedHighlight(model, worstColumn, kRow);
    }
}

TEST_F(FaceShadingGlTest, SmoothNormalsBlendAcrossARidge) {
    // A roof: two faces meeting at x = 0, each tilted 30 degrees away from the eye.
    const float rise = std::tan(glm::radians(30.0f));
    const std::vector<glm::vec3> positions = {{-2.0f, -2.0f, -1.0f - 2.0f * rise},
                                              {0.0f, -2.0f, -1.0f},
                                              {0.0f, 2.0f, -1.0f},
                                              {-2.0f, 2.0f, -1.0f - 2.0f * rise},
                                              {2.0f, -2.0f, -1.0f - 2.0f * rise},
                                              {2.0f, 2.0f, -1.0f - 2.0f * rise}};
    const std::vector<glm::uvec3> triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
    const Rgba8 grey{180, 180, 180, 255};
    RenderMesh& mesh = _scene.mesh({1});
    fillFacesOnly(mesh, positions, triangles, std::vector<Rgba8>(4, grey));
    auto rowAt = [&](bool smooth, int x) {
        mesh.style.smoothNormals = smooth;
        return rgbAt(render(litFromTheSide()), x, kSizePx / 2).r;
    };
    constexpr int kLeft = kSizePx / 2 - 2;
    constexpr int kRight = kSizePx / 2 + 1;
    // Flat: the light from the right lights the right face more, with a step at the ridge.
    EXPECT_GT(rowAt(false, kRight) - rowAt(false, kLeft), 20.0f);
    EXPECT_NEAR(rowAt(false, kLeft), rowAt(false, kLeft - 20), 1.0f) << "flat is constant";
    // Smooth: the ridge's vertices share the mean normal, so the step is gone and the
    // colour changes across each face instead.
    EXPECT_LT(std::abs(rowAt(true, kRight) - rowAt(true, kLeft)), 6.0f);
    EXPECT_GT(std::abs(rowAt(true, kLeft) - rowAt(true, kLeft - 20)), 5.0f);
    // Back to flat, the normals go.
    const std::uint64_t smoothBytes = mesh.stats().gpuBytes;
    mesh.style.smoothNormals = false;
    render(litFromTheSide());
    EXPECT_EQ(mesh.stats().gpuBytes, smoothBytes - positions.size() * sizeof(glm::vec3));
}

}  // namespace
}  // namespace nb::viewer::render
