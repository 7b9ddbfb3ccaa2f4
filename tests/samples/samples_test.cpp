// The samples, run as a user runs them: each against a real headless viewer process,
// then checked through the world the viewer reports (snapshot) and the files it wrote.
#include <gtest/gtest.h>

#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>
#include <string>

#include "child_process.h"
#include "nb/nb.h"
#include "scene_pixels.h"

namespace {

using nb::testsupport::ChildProcess;
using nb::testsupport::requiredEnv;
using nb::testsupport::TempDir;
using namespace std::chrono_literals;

class SamplesTest : public ::testing::Test {
protected:
    void SetUp() override {
        _endpoint = _dir.endpoint();
        _viewer = nb::testsupport::startViewer(_dir, _endpoint);
    }

    // Runs a sample to completion and expects exit code 0.
    void runSample(const std::string& name, const std::vector<std::string>& args = {}) {
        ChildProcess sample(requiredEnv("NUBUCK_BIN_DIR") + "/" + name, args,
                            _dir.path() + "/" + name + ".log", {"NUBUCK_VIEWER=" + _endpoint});
        const std::optional<int> code = sample.wait(120s);
        ASSERT_TRUE(code.has_value()) << name << " did not finish:\n" << sample.output();
        ASSERT_EQ(*code, 0) << name << " failed:\n"
                            << sample.output() << "\nviewer:\n"
                            << _viewer.output();
    }

    nb::Snapshot snapshot() {
        nb::ConnectOptions options;
        options.endpoint = _endpoint;
        options.clientName = "samples-test";
        nb::Result<nb::Session> session = nb::Session::tryConnect(options);
        if (!session)
            throw std::runtime_error(session.error().message);
        nb::Result<nb::Snapshot> shot = session.value().trySnapshot();
        if (!shot)
            throw std::runtime_error(shot.error().message);
        return std::move(shot).value();
    }

    static const nb::MeshSnapshot& meshNamed(const nb::Snapshot& world, const std::string& name) {
        for (const nb::MeshSnapshot& mesh : world.meshes)
            if (mesh.properties.name == name)
                return mesh;
        throw std::runtime_error("no mesh named " + name);
    }

    // A view of a sample frames its scene: much of the middle of the picture shows it, and
    // its top left corner shows only the background. (Counting colours cannot tell: the
    // background gradient alone has over a hundred.)
    static void expectShowsAFramedScene(const QImage& image, const std::string& what) {
        auto fractionIn = [&](nb::testsupport::ViewRegion region) {
            return nb::testsupport::sceneFraction(
                image.width(), image.height(), region, [&](int x, int y) {
                    const QRgb p = image.pixel(x, y);
                    return std::array<int, 3>{qRed(p), qGreen(p), qBlue(p)};
                });
        };
        EXPECT_GT(fractionIn({0.3f, 0.3f, 0.7f, 0.7f}), 0.25)
            << what << " shows little but the background where the scene must be";
        EXPECT_LT(fractionIn({0.0f, 0.0f, 0.2f, 0.2f}), 0.02)
            << what << " does not show the background in its top left corner";
    }

    // The SVG drawing at `path` rasterized by Qt's SVG renderer; a null image when it does
    // not read as SVG of that size.
    static QImage drawSvg(const std::string& path, QSize size) {
        QSvgRenderer svg(QString::fromStdString(path));
        EXPECT_TRUE(svg.isValid()) << path << " is missing or not SVG";
        EXPECT_EQ(svg.defaultSize(), size) << path;
        QImage drawn(size / 4, QImage::Format_RGB32);
        drawn.fill(Qt::black);
        QPainter painter(&drawn);
        svg.render(&painter);
        painter.end();
        return drawn;
    }

    TempDir _dir;
    std::string _endpoint;
    ChildProcess _viewer;
};

TEST_F(SamplesTest, HelloMeshShowsATetrahedron) {
    runSample("hello_mesh");
    const nb::Snapshot world = snapshot();
    const nb::MeshSnapshot& mesh = meshNamed(world, "Tetrahedron");
    EXPECT_EQ(mesh.graph.vertexCount(), 4u);
    EXPECT_EQ(mesh.graph.edgeCount(), 6u);
    EXPECT_EQ(mesh.graph.faceCount(), 4u);
    EXPECT_FALSE(mesh.ownerConnected) << "hello_mesh has exited";
}

TEST_F(SamplesTest, CgalConvexHullShowsInputHullAndLabelExactly) {
    runSample("cgal_convex_hull", {"--no-wait"});
    const nb::Snapshot world = snapshot();
    const nb::MeshSnapshot& input = meshNamed(world, "Input points");
    const nb::MeshSnapshot& hull = meshNamed(world, "Convex hull");
    ASSERT_EQ(input.graph.vertexCount(), 200u);

    std::set<std::string> inputPoints;
    for (nb::VertexId v : input.graph.vertices()) {
        const std::optional<nb::ExactPoint3> p = input.graph.exactPosition(v);
        ASSERT_TRUE(p.has_value()) << "the exact kernel's coordinates reach the viewer";
        inputPoints.insert(p->x.text() + " " + p->y.text() + " " + p->z.text());
    }
    // Every hull vertex is one of the input points, digit for digit.
    ASSERT_GE(hull.graph.vertexCount(), 4u);
    for (nb::VertexId v : hull.graph.vertices()) {
        const std::optional<nb::ExactPoint3> p = hull.graph.exactPosition(v);
        ASSERT_TRUE(p.has_value());
        EXPECT_TRUE(inputPoints.count(p->x.text() + " " + p->y.text() + " " + p->z.text()));
    }
    // A closed convex polyhedron: Euler characteristic 2.
    const long euler = static_cast<long>(hull.graph.vertexCount()) -
                       static_cast<long>(hull.graph.edgeCount()) +
                       static_cast<long>(hull.graph.faceCount());
    EXPECT_EQ(euler, 2);
    ASSERT_EQ(world.texts.size(), 1u);
    EXPECT_NE(world.texts[0].properties.text.value_or("").find("convex hull"), std::string::npos);
}

TEST_F(SamplesTest, Delaunay3DemoInsertsEveryPointStepByStep) {
    // A viewer without step buttons lets every checkpoint go on at once.
    runSample("delaunay3_demo", {"--points", "20", "--no-wait"});
    const nb::Snapshot world = snapshot();
    const nb::MeshSnapshot& points = meshNamed(world, "Points");
    EXPECT_EQ(points.graph.vertexCount(), 20u);
    // Only the last point inserted is marked.
    int marked = 0;
    for (nb::VertexId v : points.graph.vertices())
        marked += points.graph.size(v).value_or(0.0f) > 10.0f;
    EXPECT_EQ(marked, 1);
    // Every tetrahedron is its own closed solid: four corners, four triangles.
    const nb::MeshSnapshot& cells = meshNamed(world, "Delaunay tetrahedra");
    const std::size_t tetrahedra = cells.graph.faceCount() / 4;
    ASSERT_GE(tetrahedra, 20u);
    EXPECT_EQ(cells.graph.vertexCount(), 4 * tetrahedra);
    EXPECT_EQ(cells.graph.faceCount(), 4 * tetrahedra);
    // The last insertion's tetrahedra are orange, the rest are not.
    std::size_t orange = 0;
    for (nb::FaceId f : cells.graph.faces()) {
        const std::optional<nb::Color> c = cells.graph.color(f);
        ASSERT_TRUE(c.has_value());
        orange += c->r > 0.95f && c->g > 0.5f && c->g < 0.6f && c->b < 0.15f;
    }
    EXPECT_GT(orange, 0u);
    EXPECT_EQ(orange % 4, 0u);
    EXPECT_LT(orange, cells.graph.faceCount());
}

TEST_F(SamplesTest, Delaunay3DemoRendersItsViewsHeadless) {
    const std::string out = _dir.path() + "/shots";
    std::filesystem::create_directories(out);
    runSample("delaunay3_demo", {"--screenshots", out, "--points", "16"});
    for (const char* name : {"delaunay3-overview", "delaunay3-front"}) {
        const std::string path = out + "/" + name + ".png";
        const QImage image(QString::fromStdString(path));
        ASSERT_FALSE(image.isNull()) << path << " is missing or not a PNG";
        EXPECT_EQ(image.size(), QSize(1200, 900));
        expectShowsAFramedScene(image, path);
        const std::string svgPath = out + "/" + name + ".svg";
        expectShowsAFramedScene(drawSvg(svgPath, QSize(1200, 900)), svgPath);
    }
}

TEST_F(SamplesTest, VdhDemoRendersItsViewsHeadless) {
    const std::string out = _dir.path() + "/shots";
    std::filesystem::create_directories(out);
    runSample("vdh_demo", {"--screenshots", out, "--sites", "30"});
    for (const char* name : {"vdh-overview", "vdh-top", "vdh-side"}) {
        const std::string path = out + "/" + name + ".png";
        QImage image(QString::fromStdString(path));
        ASSERT_FALSE(image.isNull()) << path << " is missing or not a PNG";
        EXPECT_EQ(image.width(), 1600);
        EXPECT_EQ(image.height(), 1200);
        expectShowsAFramedScene(image, path);
        // The same view as a vector drawing, which Qt's SVG renderer reads and draws alike.
        const std::string svgPath = out + "/" + name + ".svg";
        expectShowsAFramedScene(drawSvg(svgPath, QSize(1600, 1200)), svgPath);
    }
    const nb::Snapshot world = snapshot();
    EXPECT_EQ(meshNamed(world, "Sites").graph.vertexCount(), 30u);
    const nb::MeshSnapshot& delaunay = meshNamed(world, "Delaunay triangulation");
    EXPECT_EQ(delaunay.graph.vertexCount(), 30u);
    EXPECT_GT(meshNamed(world, "Voronoi diagram").graph.faceCount(), 0u);
    EXPECT_GT(meshNamed(world, "Lifted convex hull").graph.faceCount(), 0u);
}

}  // namespace
