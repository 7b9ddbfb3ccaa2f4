// The samples, run as a user runs them: each against a real headless viewer process,
// then checked through the world the viewer reports (snapshot) and the files it wrote.
#include <gtest/gtest.h>

#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "child_process.h"
#include "nb/nb.h"
#include "scene_pixels.h"

namespace {

using nb::testsupport::ChildProcess;
using nb::testsupport::requiredEnv;
using nb::testsupport::TempDir;
using namespace std::chrono_literals;

// The viewer's world as another client sees it every 20 ms while a sample runs: what an
// animation shows between two updates, which the world at the end no longer holds.
class WorldWatch {
public:
    explicit WorldWatch(const std::string& endpoint)
        : _thread([this, endpoint](std::stop_token stop) { watch(endpoint, stop); }) {}

    // Stops watching; the snapshots taken, oldest first.
    std::vector<nb::Snapshot> stop() {
        _thread.request_stop();
        _thread.join();
        std::lock_guard lock(_mutex);
        return std::move(_seen);
    }

private:
    void watch(const std::string& endpoint, std::stop_token stop) {
        nb::ConnectOptions options;
        options.endpoint = endpoint;
        options.clientName = "samples-watch";
        nb::Result<nb::Session> session = nb::Session::tryConnect(options);
        while (session && !stop.stop_requested()) {
            nb::Result<nb::Snapshot> shot = session.value().trySnapshot();
            if (shot) {
                std::lock_guard lock(_mutex);
                _seen.push_back(std::move(shot).value());
            }
            std::this_thread::sleep_for(20ms);
        }
    }

    std::mutex _mutex;
    std::vector<nb::Snapshot> _seen;
    std::jthread _thread;
};

// The mesh called `name` in `world`, or nothing.
const nb::MeshSnapshot* findMesh(const nb::Snapshot& world, const std::string& name) {
    for (const nb::MeshSnapshot& mesh : world.meshes)
        if (mesh.properties.name == name)
            return &mesh;
    return nullptr;
}

class SamplesTest : public ::testing::Test {
protected:
    void SetUp() override {
        _endpoint = _dir.endpoint();
        _viewer = nb::testsupport::startViewer(_dir, _endpoint);
    }

    struct SampleRun {
        std::optional<int> code;  // nothing: it did not finish in time
        std::string output;
    };

    // Runs a sample to completion and returns its exit code and output.
    SampleRun launchSample(const std::string& name, const std::vector<std::string>& args) {
        ChildProcess sample(requiredEnv("NUBUCK_BIN_DIR") + "/" + name, args,
                            _dir.path() + "/" + name + ".log", {"NUBUCK_VIEWER=" + _endpoint});
        const std::optional<int> code = sample.wait(120s);
        return {code, sample.output()};
    }

    // Runs a sample to completion and expects exit code 0; `output` receives its output.
    void runSample(const std::string& name, const std::vector<std::string>& args = {},
                   std::string* output = nullptr) {
        const SampleRun run = launchSample(name, args);
        if (output)
            *output = run.output;
        ASSERT_TRUE(run.code.has_value()) << name << " did not finish:\n" << run.output;
        ASSERT_EQ(*run.code, 0) << name << " failed:\n"
                                << run.output << "\nviewer:\n"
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
        if (const nb::MeshSnapshot* mesh = findMesh(world, name))
            return *mesh;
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

    // Each named view in `dir` is a PNG and an SVG of 1200 x 900 framing the scene.
    static void expectFramedViews(const std::string& dir,
                                  std::initializer_list<const char*> names) {
        for (const char* name : names) {
            const std::string path = dir + "/" + name + ".png";
            const QImage image(QString::fromStdString(path));
            ASSERT_FALSE(image.isNull()) << path << " is missing or not a PNG";
            EXPECT_EQ(image.size(), QSize(1200, 900));
            expectShowsAFramedScene(image, path);
            const std::string svgPath = dir + "/" + name + ".svg";
            expectShowsAFramedScene(drawSvg(svgPath, QSize(1200, 900)), svgPath);
        }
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

// Whether each corner of delaunay3_demo's tetrahedra is an inserted point shrunk towards
// its cell's centroid by the demo's default 25 %.
bool tetrahedraAtRest(const nb::Snapshot& world) {
    const nb::MeshSnapshot* cells = findMesh(world, "Delaunay tetrahedra");
    const nb::MeshSnapshot* points = findMesh(world, "Points");
    if (!cells || !points)
        return false;
    std::map<std::uint32_t, std::set<std::uint32_t>> cellOf;  // corner -> its cell's corners
    for (nb::FaceId f : cells->graph.faces())
        for (nb::VertexId u : cells->graph.faceVertices(f))
            for (nb::VertexId v : cells->graph.faceVertices(f))
                cellOf[u.value()].insert(v.value());
    for (const auto& [corner, cell] : cellOf) {
        nb::Vec3 centroid{0, 0, 0};
        for (std::uint32_t v : cell) {
            const nb::Vec3 p = cells->graph.position(nb::VertexId{v});
            centroid = {centroid.x + p.x / 4, centroid.y + p.y / 4, centroid.z + p.z / 4};
        }
        const nb::Vec3 c = cells->graph.position(nb::VertexId{corner});
        const nb::Vec3 unshrunk{centroid.x + (c.x - centroid.x) / 0.75,
                                centroid.y + (c.y - centroid.y) / 0.75,
                                centroid.z + (c.z - centroid.z) / 0.75};
        bool found = false;
        for (nb::VertexId v : points->graph.vertices()) {
            const nb::Vec3 p = points->graph.position(v);
            found =
                found || std::hypot(p.x - unshrunk.x, p.y - unshrunk.y, p.z - unshrunk.z) < 1e-9;
        }
        if (cell.size() != 4 || !found)
            return false;
    }
    return true;
}

TEST_F(SamplesTest, Delaunay3DemoInsertsEveryPointStepByStep) {
    // A viewer without step buttons lets every checkpoint go on at once.
    WorldWatch watch(_endpoint);
    runSample("delaunay3_demo", {"--points", "20", "--no-wait"});
    const std::vector<nb::Snapshot> seen = watch.stop();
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

    // At rest, every corner of a tetrahedron is an inserted point moved a quarter of the
    // way to its cell's centroid. While the new tetrahedra of an insertion explode from
    // packed to there, their corners are not: the watch saw such states.
    EXPECT_TRUE(tetrahedraAtRest(world));
    const auto moving = std::count_if(seen.begin(), seen.end(), [](const nb::Snapshot& shot) {
        return findMesh(shot, "Delaunay tetrahedra") && !tetrahedraAtRest(shot);
    });
    EXPECT_GT(moving, 0) << "no tetrahedra seen exploding in " << seen.size() << " snapshots";
}

TEST_F(SamplesTest, Delaunay3DemoRendersItsViewsHeadless) {
    const std::string out = _dir.path() + "/shots";
    std::filesystem::create_directories(out);
    runSample("delaunay3_demo", {"--screenshots", out, "--points", "16"});
    expectFramedViews(out, {"delaunay3-overview", "delaunay3-front"});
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

// ---- the Preparata-Hong merge and the Lawson flips -----------------------------------

const std::string kPreparataHongDir = NUBUCK_SAMPLES_DIR "/preparata_hong";

// The faces of a mesh all support its vertices: no vertex lies in front of a face's
// plane (doubles, with a tolerance far below the inputs' spacing).
void expectConvex(const nb::Graph& graph, const std::string& what) {
    const std::vector<nb::VertexId> vertices = graph.vertices();
    for (nb::FaceId f : graph.faces()) {
        const auto cycle = graph.faceVertices(f);
        ASSERT_GE(cycle.size(), 3u);
        const nb::Vec3 a = graph.position(cycle[0]), b = graph.position(cycle[1]),
                       c = graph.position(cycle[2]);
        const nb::Vec3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
        const nb::Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
        for (nb::VertexId w : vertices) {
            const nb::Vec3 p = graph.position(w);
            const double height = n.x * (p.x - a.x) + n.y * (p.y - a.y) + n.z * (p.z - a.z);
            EXPECT_LT(height, 1e-9)
                << what << ": vertex " << w.value() << " lies in front of face " << f.value();
        }
    }
}

long eulerCharacteristic(const nb::Graph& graph) {
    return static_cast<long>(graph.vertexCount()) - static_cast<long>(graph.edgeCount()) +
           static_cast<long>(graph.faceCount());
}

TEST_F(SamplesTest, PreparataHongMergesWedgeAndBoxThroughATwiceVisitedShadowEdge) {
    std::string output;
    WorldWatch watch(_endpoint);
    runSample("preparata_hong", {"--no-wait"}, &output);
    const std::vector<nb::Snapshot> seen = watch.stop();
    // The sample compares its hull with CGAL's convex_hull_3 itself (exit status 3 if
    // they differ); the ridge of the wedge is a shadow edge on both of its sides.
    EXPECT_NE(output.find("equals CGAL's convex_hull_3"), std::string::npos) << output;
    EXPECT_NE(output.find("most visited shadow edges: left 2, right 1"), std::string::npos)
        << output;

    const nb::Snapshot world = snapshot();
    const nb::MeshSnapshot& hull = meshNamed(world, "Merged hull");
    // All 6 + 8 corners but the two wedge corners behind the box.
    EXPECT_EQ(hull.graph.vertexCount(), 12u);
    EXPECT_EQ(eulerCharacteristic(hull.graph), 2);
    expectConvex(hull.graph, "the merged hull");
    std::set<std::string> exact;
    for (nb::VertexId v : hull.graph.vertices()) {
        const std::optional<nb::ExactPoint3> p = hull.graph.exactPosition(v);
        ASSERT_TRUE(p.has_value()) << "the exact kernel's coordinates reach the viewer";
        exact.insert(p->x.text() + " " + p->y.text() + " " + p->z.text());
    }
    EXPECT_TRUE(exact.count("0 0 3")) << "the ridge's back end is on the hull";
    EXPECT_TRUE(exact.count("1 1/10 22/7")) << "the ridge's front end is on the hull";

    // The shadow edges are purple: the ridge and the rest of the circuit on each side.
    for (const char* name : {"Left polyhedron", "Right polyhedron"}) {
        const nb::MeshSnapshot& side = meshNamed(world, name);
        int purple = 0;
        for (nb::EdgeId e : side.graph.edges()) {
            const std::optional<nb::Color> c = side.graph.color(e);
            purple += c && c->r > 0.5f && c->r < 0.7f && c->g < 0.3f && c->b > 0.8f;
        }
        EXPECT_GE(purple, 3) << name;
    }
    EXPECT_GT(meshNamed(world, "Wrapping faces").graph.faceCount(), 0u);

    // Before the wrap the inputs slid apart along x and came back: the left one was seen
    // left of where it ends, the right one right of it.
    auto xRange = [](const nb::Graph& graph) {
        double lo = 1e300, hi = -1e300;
        for (nb::VertexId v : graph.vertices()) {
            lo = std::min(lo, graph.position(v).x);
            hi = std::max(hi, graph.position(v).x);
        }
        return std::pair{lo, hi};
    };
    const double leftEnd = xRange(meshNamed(world, "Left polyhedron").graph).first;
    const double rightEnd = xRange(meshNamed(world, "Right polyhedron").graph).second;
    double leftmost = 1e300, rightmost = -1e300;
    for (const nb::Snapshot& shot : seen) {
        const nb::MeshSnapshot* left = findMesh(shot, "Left polyhedron");
        const nb::MeshSnapshot* right = findMesh(shot, "Right polyhedron");
        if (left && right && left->graph.vertexCount() > 0 && right->graph.vertexCount() > 0) {
            leftmost = std::min(leftmost, xRange(left->graph).first);
            rightmost = std::max(rightmost, xRange(right->graph).second);
        }
    }
    const double width = rightEnd - leftEnd;
    EXPECT_LT(leftmost, leftEnd - 0.05 * width) << "the left input never slid apart";
    EXPECT_GT(rightmost, rightEnd + 0.05 * width) << "the right input never slid apart";
}

TEST_F(SamplesTest, PreparataHongRunsTheWholeDivideAndConquer) {
    std::string output;
    runSample("preparata_hong", {"--full", "40", "--no-wait"}, &output);
    // 40 points: 8 leaves of 5 points, 7 merges, each checked against convex_hull_3.
    EXPECT_NE(output.find("8 leaves, 7 merge(s)"), std::string::npos) << output;
    EXPECT_NE(output.find("equals CGAL's convex_hull_3"), std::string::npos) << output;
    const nb::Snapshot world = snapshot();
    const nb::MeshSnapshot& hull = meshNamed(world, "Merged hull");
    EXPECT_EQ(eulerCharacteristic(hull.graph), 2);
    expectConvex(hull.graph, "the hull of 40 points");
    EXPECT_FALSE(meshNamed(world, "Leaf hull").properties.visible.value_or(true))
        << "the last leaf is put away once merged";
}

// Input the merge cannot use is declined with a reason (exit status 4).
TEST_F(SamplesTest, PreparataHongDeclinesUnusableInput) {
    const std::string wedge = kPreparataHongDir + "/wedge.geom";
    const std::string box = kPreparataHongDir + "/box.geom";
    // The wedge with its ridge's front end pushed into the solid: not convex.
    const std::string dented = _dir.path() + "/dented.geom";
    {
        std::ifstream in(wedge);
        std::ofstream out(dented);
        for (std::string line; std::getline(in, line);)
            out << (line.rfind("1.0 0.1 3.14", 0) == 0 ? "0.5 0 0.5 1/2 0 1/2" : line) << "\n";
    }
    // The pair as the thesis builds it, axis-aligned: a cube whose face x = 1 is merged
    // into an edge moved along +y, and a box; their bottoms and tops are coplanar.
    const std::string cubeWedge = _dir.path() + "/cube_wedge.geom";
    const std::string cubeBox = _dir.path() + "/cube_box.geom";
    std::ofstream(cubeWedge) << "nubuck-geom 1\nvertices 6\n-1 -1 -1\n-1 1 -1\n-1 -1 1\n"
                                "-1 1 1\n1 2 -1\n1 2 1\nedges 0\nfaces 5\n4 0 2 3 1\n"
                                "3 0 1 4\n3 2 5 3\n4 0 4 5 2\n4 1 3 5 4\nend\n";
    std::ofstream(cubeBox) << "nubuck-geom 1\nvertices 8\n2 -1 -1\n4 -1 -1\n2 1 -1\n"
                              "4 1 -1\n2 -1 1\n4 -1 1\n2 1 1\n4 1 1\nedges 0\nfaces 6\n"
                              "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n"
                              "4 1 3 7 5\nend\n";
    struct Case {
        const char* what;
        std::vector<std::string> args;
        const char* reason;
    };
    const Case cases[] = {
        {"one mesh only", {wedge}, "the merge needs two polyhedra, 1 given"},
        {"nothing selected", {"--selection"}, "select exactly two meshes"},
        {"non-convex", {dented, box}, "is not strictly convex"},
        {"overlapping in x", {wedge, wedge}, "not separated along x"},
        {"coplanar across the two", {cubeWedge, cubeBox}, "not in general position"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args = c.args;
        args.push_back("--no-wait");
        const SampleRun run = launchSample("preparata_hong", args);
        ASSERT_TRUE(run.code.has_value()) << c.what;
        EXPECT_EQ(*run.code, 4) << c.what << ":\n" << run.output;
        EXPECT_NE(run.output.find(c.reason), std::string::npos) << c.what << ":\n" << run.output;
    }
}

TEST_F(SamplesTest, PreparataHongRendersTheMergeHeadless) {
    const std::string out = _dir.path() + "/shots";
    std::filesystem::create_directories(out);
    runSample("preparata_hong", {"--screenshots", out});
    expectFramedViews(out, {"preparata-hong-wrap", "preparata-hong-hull"});
}

TEST_F(SamplesTest, LawsonFlipsReachTheDelaunayTriangulation) {
    std::string output;
    WorldWatch watch(_endpoint);
    runSample("lawson_flips", {"--points", "30", "--no-wait"}, &output);
    const std::vector<nb::Snapshot> seen = watch.stop();
    EXPECT_NE(output.find("equal CGAL's Delaunay_triangulation_2"), std::string::npos) << output;
    EXPECT_EQ(output.find(" 0 flips"), std::string::npos) << "the start was already Delaunay";

    const nb::Snapshot world = snapshot();
    const nb::MeshSnapshot& plane = meshNamed(world, "Triangulation");
    ASSERT_EQ(plane.graph.vertexCount(), 30u);
    // Empty circles, checked here in doubles: no vertex lies inside a triangle's
    // circumcircle.
    for (nb::FaceId f : plane.graph.faces()) {
        const auto t = plane.graph.faceVertices(f);
        ASSERT_EQ(t.size(), 3u);
        const nb::Vec3 a = plane.graph.position(t[0]), b = plane.graph.position(t[1]),
                       c = plane.graph.position(t[2]);
        for (nb::VertexId v : plane.graph.vertices()) {
            const nb::Vec3 d = plane.graph.position(v);
            const double m[3][3] = {
                {a.x - d.x, a.y - d.y, (a.x - d.x) * (a.x - d.x) + (a.y - d.y) * (a.y - d.y)},
                {b.x - d.x, b.y - d.y, (b.x - d.x) * (b.x - d.x) + (b.y - d.y) * (b.y - d.y)},
                {c.x - d.x, c.y - d.y, (c.x - d.x) * (c.x - d.x) + (c.y - d.y) * (c.y - d.y)}};
            const double inCircle = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                                    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                                    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
            EXPECT_LT(inCircle, 1e-12)
                << "vertex " << v.value() << " inside triangle " << f.value();
        }
    }
    // The lifted copy sits on the paraboloid and is convex from below.
    const nb::MeshSnapshot& lifted = meshNamed(world, "Lifted triangulation");
    EXPECT_EQ(lifted.graph.faceCount(), plane.graph.faceCount());
    for (nb::VertexId v : lifted.graph.vertices()) {
        const nb::Vec3 p = lifted.graph.position(v);
        EXPECT_NEAR(p.z, p.x * p.x + p.y * p.y, 1e-12);
    }
    EXPECT_FALSE(meshNamed(world, "Lifted tetrahedron").properties.visible.value_or(true))
        << "the tetrahedron of the last flip is put away when done";

    // A flipped edge blends from red to green: colours between the two were seen.
    int blending = 0;
    for (const nb::Snapshot& shot : seen) {
        if (const nb::MeshSnapshot* mesh = findMesh(shot, "Triangulation")) {
            for (nb::EdgeId e : mesh->graph.edges()) {
                const std::optional<nb::Color> c = mesh->graph.color(e);
                blending += c && c->r > 0.25f && c->r < 0.75f && c->g > 0.25f && c->g < 0.55f;
            }
        }
    }
    EXPECT_GT(blending, 0) << "no edge between red and green in " << seen.size() << " snapshots";
}

TEST_F(SamplesTest, LawsonFlipsRenderAFlipHeadless) {
    const std::string out = _dir.path() + "/shots";
    std::filesystem::create_directories(out);
    runSample("lawson_flips", {"--screenshots", out});
    for (const char* name : {"lawson-flips-flip", "lawson-flips-done"}) {
        const std::string path = out + "/" + name + ".png";
        const QImage image(QString::fromStdString(path));
        ASSERT_FALSE(image.isNull()) << path << " is missing or not a PNG";
        EXPECT_EQ(image.size(), QSize(1200, 900));
        const std::string svgPath = out + "/" + name + ".svg";
        EXPECT_FALSE(drawSvg(svgPath, QSize(1200, 900)).isNull()) << svgPath;
    }
}

}  // namespace
