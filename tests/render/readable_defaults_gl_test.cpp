// A mesh whose client did not choose what it draws shows what is readable: a dense surface
// shaded without its edges and vertices (which appear as the camera comes close), a point
// set as points, a 2-D triangulation and a small polyhedron with all their elements. The
// world -> scene sync -> renderer path, as the viewer draws it, against golden images.
#include "gl_test_context.h"
#include "golden_image.h"
#include "test_scenes.h"
#include "viewer/render/offscreen_renderer.h"
#include "viewer/render/readable_detail.h"
#include "viewer/scene/scene_sync.h"
#include "viewer/scene/svg_export.h"
#include "viewer/world/world.h"

#include <cmath>
#include <filesystem>
#include <vector>

namespace nb::viewer::scene {
namespace {

using render::testing::expectMatchesGolden;
constexpr glm::ivec2 kSize{240, 180};

struct Shape {
    std::vector<double> positions;       // xyz per vertex
    std::vector<std::uint32_t> corners;  // 3 per triangle; empty: no faces
    std::vector<std::uint32_t> edges;    // 2 per edge without a face
};

// A sphere of radius 1 by latitude and longitude: (rings - 1) * segments + 2 vertices.
Shape sphere(int rings, int segments) {
    Shape s;
    const double pi = 3.14159265358979323846;
    s.positions.insert(s.positions.end(), {0, 0, 1});
    for (int r = 1; r < rings; ++r) {
        const double theta = pi * r / rings;
        for (int k = 0; k < segments; ++k) {
            const double phi = 2 * pi * k / segments;
            s.positions.insert(s.positions.end(),
                               {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                std::cos(theta)});
        }
    }
    s.positions.insert(s.positions.end(), {0, 0, -1});
    const auto at = [&](int r, int k) {
        return std::uint32_t(1 + (r - 1) * segments + k % segments);
    };
    const std::uint32_t south = std::uint32_t(s.positions.size() / 3 - 1);
    for (int k = 0; k < segments; ++k) {
        s.corners.insert(s.corners.end(), {0, at(1, k), at(1, k + 1)});
        s.corners.insert(s.corners.end(), {south, at(rings - 1, k + 1), at(rings - 1, k)});
    }
    for (int r = 1; r + 1 < rings; ++r) {
        for (int k = 0; k < segments; ++k) {
            s.corners.insert(s.corners.end(), {at(r, k), at(r + 1, k), at(r + 1, k + 1)});
            s.corners.insert(s.corners.end(), {at(r, k), at(r + 1, k + 1), at(r, k + 1)});
        }
    }
    return s;
}

// An n x n grid in the plane z = 0 over [-1, 1]^2, each square cut into two triangles.
Shape planeTriangulation(int n) {
    Shape s;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            s.positions.insert(s.positions.end(), {-1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n, 0.0});
    const auto at = [&](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            s.corners.insert(s.corners.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            s.corners.insert(s.corners.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return s;
}

// Points on a spiral over the sphere: no faces, no edges.
Shape pointSet(int count) {
    Shape s;
    for (int i = 0; i < count; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / count;
        const double r = std::sqrt(1.0 - z * z), phi = 2.399963229728653 * i;
        s.positions.insert(s.positions.end(), {r * std::cos(phi), r * std::sin(phi), z});
    }
    return s;
}

// A regular octahedron of radius 1.
Shape octahedron() {
    return {{1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1},
            {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5},
            {}};
}

class ReadableDefaultsGlTest : public render::testing::GlTest {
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

    // The shape as a client sends it with no render mode of its own.
    void show(const Shape& shape) {
        const MeshKey key{ClientInstance{7}, 1};
        ASSERT_FALSE(_world.createMesh(key, MeshPropertiesUpdate{}).has_value());
        GraphDiffView diff;
        diff.reset = true;
        diff.addedVertices.positions = shape.positions;
        diff.addedFaces.uniformSize = 3;
        diff.addedFaces.vertexIds = shape.corners;
        diff.addedEdges.endpoints = shape.edges;
        const CommandResult result = _world.applyGraphDiff(key, diff);
        ASSERT_FALSE(result.has_value()) << result->message;
        _sync.update(_world);
        input::Bounds bounds;
        for (std::size_t i = 0; i + 2 < shape.positions.size(); i += 3)
            bounds.add(
                glm::vec3(shape.positions[i], shape.positions[i + 1], shape.positions[i + 2]));
        _camera.frameContent(bounds, float(kSize.x) / float(kSize.y));
    }

    render::RgbaImage draw() {
        std::string error;
        auto image = render::renderImage(
            _renderer, _scene, render::testing::frameFor(_camera, kSize), kSize, {}, error);
        EXPECT_TRUE(image.has_value()) << error;
        return image.value_or(render::RgbaImage{});
    }

    // How often `tag` occurs in the SVG export of the view.
    std::size_t svgCount(const std::string& tag) {
        SvgView view;
        view.viewFromWorld = _camera.viewFromWorld();
        view.clipFromView = _camera.clipFromView(float(kSize.x) / float(kSize.y));
        view.sizePx = kSize;
        std::string error;
        const std::string svg = exportSvg(_world, view, error);
        EXPECT_FALSE(svg.empty()) << error;
        std::size_t count = 0;
        for (std::size_t at = svg.find(tag); at != std::string::npos; at = svg.find(tag, at + 1))
            ++count;
        return count;
    }

    World _world;
    render::Renderer _renderer;
    render::RenderScene _scene;
    SceneSync _sync{_scene};
    input::Camera _camera;
};

TEST_F(ReadableDefaultsGlTest, ADenseSurfaceShowsShadedAndItsEdgesAppearClose) {
    show(sphere(120, 240));  // 57,600 triangles, edges about 0.026 long
    expectMatchesGolden(draw(), "defaults_dense_mesh");
    EXPECT_GT(_renderer.lastFrame().triangles, 57000u);
    EXPECT_EQ(_renderer.lastFrame().edges, 0u) << "the whole sphere in view: edges unreadable";
    EXPECT_EQ(_renderer.lastFrame().points, 0u);
    EXPECT_EQ(svgCount("<line "), 0u) << "the SVG export leaves out the same edges";
    EXPECT_EQ(svgCount("<circle "), 0u);
    // Close to the surface the edges are long enough on screen, and are drawn.
    _camera.zoom(40.0f);
    draw();
    EXPECT_GT(_renderer.lastFrame().edges, 0u);
    // A client that asks for everything gets everything.
    MeshPropertiesUpdate all;
    all.renderMode = kRenderAll;
    ASSERT_FALSE(_world.setMeshProperties(MeshKey{ClientInstance{7}, 1}, all).has_value());
    _sync.update(_world);
    _camera = {};
    input::Bounds bounds;
    bounds.add(glm::vec3(-1.0f));
    bounds.add(glm::vec3(1.0f));
    _camera.frameContent(bounds, float(kSize.x) / float(kSize.y));
    draw();
    EXPECT_GT(_renderer.lastFrame().edges, 80000u);
    EXPECT_GT(_renderer.lastFrame().points, 28000u);
}

TEST_F(ReadableDefaultsGlTest, APointSetShowsItsPoints) {
    show(pointSet(2000));
    expectMatchesGolden(draw(), "defaults_point_set");
    EXPECT_EQ(_renderer.lastFrame().points, 2000u);
}

TEST_F(ReadableDefaultsGlTest, A2dTriangulationShowsAllItsElements) {
    show(planeTriangulation(6));
    expectMatchesGolden(draw(), "defaults_triangulation_2d");
    EXPECT_EQ(_renderer.lastFrame().edges, 120u);  // 6 x 7 x 2 sides + 36 diagonals
    EXPECT_EQ(_renderer.lastFrame().points, 49u);
}

TEST_F(ReadableDefaultsGlTest, ASmallPolyhedronShowsAllItsElements) {
    show(octahedron());
    expectMatchesGolden(draw(), "defaults_small_polyhedron");
    EXPECT_EQ(_renderer.lastFrame().edges, 12u);
    EXPECT_EQ(_renderer.lastFrame().points, 6u);
    EXPECT_GT(svgCount("<line "), 0u);
    EXPECT_GT(svgCount("<circle "), 0u);
}

TEST(ReadableDetail, EdgesAndVerticesByTheirLengthOnScreen) {
    using render::readableElements;
    EXPECT_FALSE(readableElements(true, true, 2.0f, 8.0f).edges);
    EXPECT_TRUE(readableElements(true, true, 7.0f, 8.0f).edges);
    EXPECT_FALSE(readableElements(true, true, 7.0f, 8.0f).vertices);
    EXPECT_TRUE(readableElements(true, true, 17.0f, 8.0f).vertices);
    EXPECT_TRUE(readableElements(false, true, 0.5f, 8.0f).edges)
        << "a graph's edges are what it is";
    EXPECT_FALSE(readableElements(false, true, 0.5f, 8.0f).vertices);
    // A point set is its points: all drawn, smaller where they crowd.
    EXPECT_TRUE(readableElements(false, false, 0.0f, 8.0f).vertices);
    EXPECT_FLOAT_EQ(readableElements(false, false, 0.0f, 8.0f).vertexScale, 0.25f);
    EXPECT_FLOAT_EQ(readableElements(false, false, 8.0f, 8.0f).vertexScale, 0.5f);
    EXPECT_FLOAT_EQ(readableElements(false, false, 40.0f, 8.0f).vertexScale, 1.0f);
    // A unit edge 10 in front of a 90-degree perspective, 200 px high: 10 px.
    const glm::mat4 perspective(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                glm::vec4(0, 0, -1, -1), glm::vec4(0, 0, -0.2f, 0));
    const glm::mat4 view(1.0f);
    EXPECT_NEAR(render::projectedLengthPx(1.0f, {0, 0, -10}, view, perspective, 200.0f), 10.0f,
                1e-4f);
    EXPECT_GT(render::projectedLengthPx(1.0f, {0, 0, 1}, view, perspective, 200.0f), 1e20f)
        << "behind the eye";
}

}  // namespace
}  // namespace nb::viewer::scene
