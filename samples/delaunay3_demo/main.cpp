// delaunay3_demo: the 3-D Delaunay triangulation built one point at a time, as exploding
// simplices. Every insertion is a step checkpoint: the viewer's Step button (F10) inserts
// the next point, Run inserts the rest. The tetrahedra the last insertion made are drawn
// orange, the others in pale colours of their own, each tetrahedron shrunk towards its
// centre so that the inside of the triangulation shows; the "Explode" slider of the
// operator's panel (Algorithms > Incremental Delaunay 3D) sets how far. The new
// tetrahedra of each insertion come in packed and explode to their place: an animation
// of their corners, accelerating, that the demo waits for before the step
// (--no-animations leaves it out).
//
//   delaunay3_demo [--points N] [--seed S] [--screenshots DIR] [--no-wait]
//                  [--no-animations]
//
// With --screenshots it runs to the end without pausing, renders two views to DIR/*.png
// and DIR/*.svg through the viewer and exits.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/point_generators_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "nb/cgal/triangulation_3.h"
#include "nb/nb.h"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel>;

struct Options {
    int points = 24;
    unsigned seed = 3;
    std::string screenshotDir;
    bool wait = true;
    bool animations = true;
};

// How long the new tetrahedra take to explode to their place, in seconds.
constexpr double kExplodeSecs = 0.35;

Options parseOptions(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        if (arg == "--points" && hasValue) {
            options.points = std::atoi(argv[++i]);
        } else if (arg == "--seed" && hasValue) {
            options.seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
        } else if (arg == "--screenshots" && hasValue) {
            options.screenshotDir = argv[++i];
        } else if (arg == "--no-wait") {
            options.wait = false;
        } else if (arg == "--no-animations") {
            options.animations = false;
        } else {
            std::fprintf(stderr,
                         "usage: delaunay3_demo [--points N] [--seed S] [--screenshots DIR] "
                         "[--no-wait] [--no-animations]\n");
            std::exit(2);
        }
    }
    if (options.points < 4 || options.points > 2000) {
        std::fprintf(stderr, "delaunay3_demo: --points must be between 4 and 2000\n");
        std::exit(2);
    }
    return options;
}

const nb::WidgetId kExplodeSlider{1};
const nb::Color kNewCell{1.0f, 0.55f, 0.1f, 1.0f};
const nb::Color kNewPoint{0.9f, 0.2f, 0.05f, 1.0f};
const nb::Color kOldPoint{0.1f, 0.1f, 0.1f, 1.0f};
constexpr float kPointSize = 7.0f;

// A pale colour of its own for a cell, stable while the cell lives (by its address).
nb::Color paleColor(const void* cell) {
    const auto key = static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(cell) >> 4);
    const double hue = std::fmod(double(key * 0x9E3779B97F4A7C15ull >> 40) / double(1 << 24), 1.0);
    auto channel = [&](double offset) {
        return float(0.8 + 0.14 * std::cos(6.283185307179586 * (hue + offset)));
    };
    return {channel(0.0), channel(1.0 / 3.0), channel(2.0 / 3.0), 1.0f};
}

// The triangulation, its tetrahedra and its points in the viewer, one insertion at a time.
class Demo {
public:
    Demo(nb::Session& session, const Options& options)
        : _session(session),
          _animates(options.animations),
          _cells(nb::cgal::Triangulation3Mode::Cells, kDefaultShrink) {
        CGAL::Random random(options.seed);
        CGAL::Random_points_in_sphere_3<Point> generator(1.0, random);
        for (int i = 0; i < options.points; ++i, ++generator) {
            _input.push_back(*generator);
        }
        _cellsMesh =
            session.createMesh({.name = "Delaunay tetrahedra",
                                .renderMode = nb::RenderMode::Faces | nb::RenderMode::Edges,
                                .defaultEdgeColor = nb::Color{0.25f, 0.25f, 0.3f, 1.0f}});
        _pointsMesh = session.createMesh({.name = "Points",
                                          .renderMode = nb::RenderMode::Vertices,
                                          .defaultVertexColor = kOldPoint,
                                          .defaultVertexSize = kPointSize});
    }

    bool done() const { return _next >= _input.size(); }
    std::size_t inserted() const { return _next; }
    std::size_t newCells() const { return _newCells.size(); }
    std::size_t cellCount() const { return _delaunay.number_of_finite_cells(); }

    // Inserts the next point and shows the result.
    void insertNext() {
        const Point& p = _input[_next++];
        const Delaunay::Vertex_handle v = _delaunay.insert(p);
        _newCells.clear();
        if (_delaunay.dimension() == 3) {
            std::vector<Delaunay::Cell_handle> incident;
            _delaunay.finite_incident_cells(v, std::back_inserter(incident));
            for (const auto& c : incident) {
                _newCells.insert(&*c);
            }
        }
        const nb::VertexId point = _points.addVertex(nb::Vec3{p.x(), p.y(), p.z()});
        if (_lastPoint) {
            _points.setColor(*_lastPoint, kOldPoint);
            _points.setSize(*_lastPoint, kPointSize);
        }
        _points.setColor(point, kNewPoint);
        _points.setSize(point, 12.0f);
        _lastPoint = point;
        if (_animates && _shrink > 0.0) {
            explodeNewCells();
        } else {
            show();
        }
    }

    void setExplode(double percent) {
        _shrink = std::clamp(percent, 0.0, 90.0) / 100.0;
        _cells.setShrink(_shrink);
        show();
    }

private:
    static constexpr double kDefaultShrink = 0.25;

    // Shows the new cells packed (their corners at the points), then moves their corners
    // to the shrunk places with a constant acceleration, the farthest in kExplodeSecs,
    // as the thesis' MoveSimplicesAnimation pushed the simplices apart.
    void explodeNewCells() {
        nb::Graph& graph = _cells.graph();
        _cells.setShrink(0.0);
        cellsUpdate();
        std::vector<nb::Vec3> packed(graph.vertexIdBound());
        for (nb::VertexId v : graph.vertices()) {
            packed[v.value()] = graph.position(v);
        }
        _cells.setShrink(_shrink);
        cellsUpdate();
        // The corners of the new cells, whose faces are orange (in the graph's 8 bits).
        const nb::Color orange = nb::Color::fromRgba8(kNewCell.toRgba8());
        std::set<std::uint32_t> corners;
        for (nb::FaceId f : graph.faces()) {
            const std::optional<nb::Color> c = graph.color(f);
            if (c && *c == orange) {
                for (nb::VertexId v : graph.faceVertices(f)) {
                    corners.insert(v.value());
                }
            }
        }
        std::vector<nb::VertexId> ids;
        std::vector<nb::Vec3> targets;
        double farthest = 0.0;
        for (std::uint32_t id : corners) {
            const nb::VertexId v{id};
            const nb::Vec3 to = graph.position(v), from = packed[id];
            farthest = std::max(farthest, std::hypot(to.x - from.x, to.y - from.y, to.z - from.z));
            ids.push_back(v);
            targets.push_back(to);
            graph.setPosition(v, from);
        }
        _session.updateMesh(_pointsMesh, _points);
        _session.updateMesh(_cellsMesh, graph);
        if (!ids.empty() && farthest > 0.0) {
            nb::Animation explode;
            explode.moveVertices(_cellsMesh, ids, targets)
                .acceleration(2.0 * farthest / (kExplodeSecs * kExplodeSecs));
            nb::Result<nb::AnimationId> started = _session.tryAnimate(explode);
            nb::Result<void> waited =
                started ? _session.tryWaitForAnimations(std::span(&started.value(), 1))
                        : nb::Result<void>(started.error());
            if (!waited) {
                _session.log(
                    "delaunay3_demo: the explosion was not shown: " + waited.error().message,
                    nb::LogLevel::Warning);
            }
        }
        // The graph as the animation left the viewer's copy.
        for (std::size_t k = 0; k < ids.size(); ++k) {
            graph.setPosition(ids[k], targets[k]);
        }
        _session.updateMesh(_cellsMesh, graph);
    }

    void cellsUpdate() {
        _cells.update(_delaunay, [this](Delaunay::Cell_handle c) -> std::optional<nb::Color> {
            return _newCells.count(&*c) ? kNewCell : paleColor(&*c);
        });
    }

    // The points first: a new tetrahedron's corners are never shown without their point.
    void show() {
        cellsUpdate();
        _session.updateMesh(_pointsMesh, _points);
        _session.updateMesh(_cellsMesh, _cells.graph());
    }

    nb::Session& _session;
    bool _animates;
    double _shrink = kDefaultShrink;
    std::vector<Point> _input;
    std::size_t _next = 0;
    Delaunay _delaunay;
    std::set<const void*> _newCells;
    nb::cgal::Triangulation3Adapter<Delaunay> _cells;
    nb::Graph _points;
    std::optional<nb::VertexId> _lastPoint;
    nb::MeshId _cellsMesh, _pointsMesh;
};

int saveScreenshots(nb::Session& session, const std::string& dir) {
    struct View {
        const char* name;
        nb::Camera camera;
    };
    const View views[] = {
        {"delaunay3-overview", {.eye = {1.9, -2.4, 1.6}, .target = {0, 0, 0}, .up = {0, 0, 1}}},
        {"delaunay3-front", {.eye = {0, -3.4, 0}, .target = {0, 0, 0}, .up = {0, 0, 1}}},
    };
    for (const View& view : views) {
        session.setCamera(view.camera);
        for (nb::ImageFormat format : {nb::ImageFormat::Png, nb::ImageFormat::Svg}) {
            const std::string path =
                dir + "/" + view.name + (format == nb::ImageFormat::Svg ? ".svg" : ".png");
            nb::Result<nb::Screenshot> shot = session.tryScreenshot(
                {.width = 1200, .height = 900, .path = path, .format = format});
            if (!shot) {
                std::fprintf(stderr, "delaunay3_demo: screenshot %s failed: %s\n", path.c_str(),
                             shot.error().message.c_str());
                return 1;
            }
            std::printf("delaunay3_demo: wrote %s\n", path.c_str());
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parseOptions(argc, argv);
    nb::Result<nb::Session> connected = nb::Session::tryConnect({.clientName = "delaunay3_demo"});
    if (!connected) {
        std::fprintf(stderr, "delaunay3_demo: %s\n", connected.error().message.c_str());
        return 1;
    }
    nb::Session session = std::move(connected).value();
    Demo demo(session, options);

    const nb::OperatorId op = session.registerOperator(
        {.menu = nb::Menu::Algorithm,
         .label = "Incremental Delaunay 3D",
         .kind = nb::OperatorKind::Algorithm,
         .description = "3-D Delaunay triangulation, one point per step, as exploding simplices"});
    session.definePanel(op, nb::Panel().slider(kExplodeSlider, "Explode", 25.0, 0.0, 90.0, 1.0));
    session.onWidget([&](const nb::WidgetEvent& event) {
        if (event.op == op && event.widget == kExplodeSlider &&
            std::holds_alternative<double>(event.value)) {
            demo.setExplode(std::get<double>(event.value));
        }
    });
    bool popped = false;
    session.onOperatorFinishRequest([&](const nb::OperatorFinishRequestEvent& event) {
        if (event.op == op) {
            popped = true;
            session.finishOperator(op);
        }
    });
    session.log("delaunay3_demo: Step (F10) inserts the next point, Run (F5) the rest");

    // One checkpoint per insertion: the user steps through the construction.
    while (!demo.done() && !popped) {
        demo.insertNext();
        const nb::StepCheckpoint checkpoint{
            "insert",
            "point " + std::to_string(demo.inserted()) + " of " + std::to_string(options.points) +
                ": " + std::to_string(demo.newCells()) + " new tetrahedra, " +
                std::to_string(demo.cellCount()) + " in all",
            std::uint32_t(demo.inserted())};
        nb::Result<nb::StepMode> answer = options.screenshotDir.empty()
                                              ? session.tryStep(checkpoint)
                                              : nb::Result<nb::StepMode>(nb::StepMode::Run);
        if (!answer) {
            std::fprintf(stderr, "delaunay3_demo: %s\n", answer.error().message.c_str());
            return 1;
        }
        if (*answer == nb::StepMode::Abort) {
            break;
        }
    }
    session.log("delaunay3_demo: " + std::to_string(demo.cellCount()) + " tetrahedra of " +
                std::to_string(demo.inserted()) + " points");
    if (nb::Result<void> synced = session.trySync(); !synced) {
        std::fprintf(stderr, "delaunay3_demo: %s\n", synced.error().message.c_str());
        return 1;
    }
    if (!options.screenshotDir.empty()) {
        return saveScreenshots(session, options.screenshotDir);
    }
    std::printf("delaunay3_demo: %zu tetrahedra of %zu points in the viewer at %s\n",
                demo.cellCount(), demo.inserted(), session.endpoint().c_str());
    while (options.wait && session.isConnected()) {
        session.processEvents(std::chrono::milliseconds{200});
    }
    return 0;
}
