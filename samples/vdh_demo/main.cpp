// vdh_demo: the Voronoi diagram, the Delaunay triangulation and the lifted convex hull
// of the same sites, side by side (the first example of the 2015 thesis). The panel of
// the "Voronoi / Delaunay / Hull" operator changes the number of sites and what is
// shown; vertex edits of the sites (VertexEdited events from the viewer's vertex editor)
// move them, and all three structures follow.
//
//   vdh_demo [--sites N] [--seed S] [--screenshots DIR] [--no-wait]
//
// With --screenshots the demo renders a few views to DIR/*.png and DIR/*.svg through the
// viewer and exits: the way to make figures on a machine without a display.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/point_generators_2.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "nb/cgal/polyhedron_3.h"
#include "nb/cgal/triangulation_2.h"
#include "nb/cgal/voronoi_2.h"
#include "nb/nb.h"

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;

struct Options {
    int sites = 40;
    unsigned seed = 7;
    std::string screenshotDir;
    bool wait = true;
};

Options parseOptions(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        if (arg == "--sites" && hasValue) {
            options.sites = std::atoi(argv[++i]);
        } else if (arg == "--seed" && hasValue) {
            options.seed = static_cast<unsigned>(std::atoi(argv[++i]));
        } else if (arg == "--screenshots" && hasValue) {
            options.screenshotDir = argv[++i];
            options.wait = false;
        } else if (arg == "--no-wait") {
            options.wait = false;
        } else {
            std::fprintf(
                stderr, "usage: vdh_demo [--sites N] [--seed S] [--screenshots DIR] [--no-wait]\n");
            std::exit(2);
        }
    }
    return options;
}

// Lifts a site onto the paraboloid z = x^2 + y^2: the lower hull of the lifted sites
// projects to the Delaunay triangulation, exactly.
Point3 lift(const Point2& p) {
    return {p.x(), p.y(), p.x() * p.x() + p.y() * p.y()};
}

const nb::WidgetId kSitesSpinBox{1};
const nb::WidgetId kShowVoronoi{2};
const nb::WidgetId kShowDelaunay{3};
const nb::WidgetId kShowHull{4};
const nb::WidgetId kReseedButton{5};

// Owns the sites and the three structures and keeps the viewer's meshes in step with
// them. Every update sends only what changed.
class Demo {
public:
    Demo(nb::Session& session, const Options& options) : _session(session), _seed(options.seed) {
        _voronoi.setBox(Voronoi::Box(-1.5, -1.5, 1.5, 1.5));
        _sitesMesh = session.createMesh({.name = "Sites",
                                         .renderMode = nb::RenderMode::Vertices,
                                         .defaultVertexColor = nb::Color{0.1f, 0.1f, 0.1f, 1.0f},
                                         .defaultVertexSize = 8.0f});
        _delaunayMesh = session.createMesh({.name = "Delaunay triangulation",
                                            .renderMode = nb::RenderMode::Edges,
                                            .worldPosition = nb::Vec3{0, 0, 0.01}});
        _voronoiMesh =
            session.createMesh({.name = "Voronoi diagram",
                                .renderMode = nb::RenderMode::Faces | nb::RenderMode::Edges});
        _hullMesh = session.createMesh({.name = "Lifted convex hull",
                                        .renderMode = nb::RenderMode::All,
                                        .transparencyMode = nb::TransparencyMode::BackFront,
                                        .opacity = 0.7f,
                                        .worldPosition = nb::Vec3{0, 0, 0.5}});
        _session.enableVertexEditor(_sitesMesh, true, 0b011);  // drag in the xy-plane
        generate(options.sites);
    }

    void generate(int count) {
        CGAL::Random random(_seed);
        CGAL::Random_points_in_disc_2<Point2> generator(1.0, random);
        _sites.clear();
        _sitesGraph.clear();
        _delaunay.clear();
        _handles.clear();
        for (int i = 0; i < count; ++i, ++generator) {
            _sites.push_back(*generator);
            _sitesGraph.addVertex(
                nb::Vec3{CGAL::to_double(generator->x()), CGAL::to_double(generator->y()), 0.0});
            _handles.push_back(_delaunay.insert(*generator));
        }
        update();
    }

    void moveSites(const nb::VertexEditedEvent& event) {
        for (std::size_t k = 0; k < event.vertices.size(); ++k) {
            const std::size_t site = event.vertices[k].value();
            if (site >= _sites.size())
                continue;
            _sites[site] = Point2(event.positions[k].x, event.positions[k].y);
            _sitesGraph.setPosition(event.vertices[k],
                                    nb::Vec3{event.positions[k].x, event.positions[k].y, 0.0});
            _handles[site] = _delaunay.move(_handles[site], _sites[site]);
        }
        update();
    }

    void reseed() {
        ++_seed;
        generate(static_cast<int>(_sites.size()));
    }

    void show(nb::MeshId mesh, bool visible) { _session.setVisible(mesh, visible); }

    nb::MeshId voronoiMesh() const { return _voronoiMesh; }
    nb::MeshId delaunayMesh() const { return _delaunayMesh; }
    nb::MeshId hullMesh() const { return _hullMesh; }

private:
    using Voronoi = nb::cgal::Voronoi2Adapter<Delaunay>;

    void update() {
        _triangulation.update(_delaunay);
        _voronoi.update(_delaunay);
        std::vector<Point3> lifted;
        for (const Point2& p : _sites)
            lifted.push_back(lift(p));
        Polyhedron hull;
        if (lifted.size() >= 4)
            CGAL::convex_hull_3(lifted.begin(), lifted.end(), hull);
        _session.updateMesh(_sitesMesh, _sitesGraph);
        _session.updateMesh(_delaunayMesh, _triangulation.graph());
        _session.updateMesh(_voronoiMesh, _voronoi.graph());
        _session.updateMesh(_hullMesh, nb::cgal::toGraph(hull));
    }

    nb::Session& _session;
    unsigned _seed;
    std::vector<Point2> _sites;
    std::vector<Delaunay::Vertex_handle> _handles;
    nb::Graph _sitesGraph;
    Delaunay _delaunay;
    nb::cgal::Triangulation2Adapter<Delaunay> _triangulation;
    Voronoi _voronoi;
    nb::MeshId _sitesMesh, _delaunayMesh, _voronoiMesh, _hullMesh;
};

int saveScreenshots(nb::Session& session, const std::string& dir) {
    struct View {
        const char* name;
        nb::Camera camera;
    };
    const View views[] = {
        {"vdh-overview", {.eye = {2.6, -3.4, 2.6}, .target = {0, 0, 0.6}, .up = {0, 0, 1}}},
        {"vdh-top", {.eye = {0, 0, 6}, .target = {0, 0, 0}, .up = {0, 1, 0}, .orthographic = true}},
        {"vdh-side", {.eye = {0, -5, 0.8}, .target = {0, 0, 0.6}, .up = {0, 0, 1}}},
    };
    for (const View& view : views) {
        session.setCamera(view.camera);
        // Each view as pixels and as a vector drawing for slides and papers.
        for (nb::ImageFormat format : {nb::ImageFormat::Png, nb::ImageFormat::Svg}) {
            const std::string path =
                dir + "/" + view.name + (format == nb::ImageFormat::Svg ? ".svg" : ".png");
            nb::Result<nb::Screenshot> shot = session.tryScreenshot(
                {.width = 1600, .height = 1200, .path = path, .format = format});
            if (!shot) {
                std::fprintf(stderr, "vdh_demo: screenshot %s failed: %s\n", path.c_str(),
                             shot.error().message.c_str());
                return 1;
            }
            std::printf("vdh_demo: wrote %s\n", path.c_str());
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parseOptions(argc, argv);
    nb::Result<nb::Session> connected = nb::Session::tryConnect({.clientName = "vdh_demo"});
    if (!connected) {
        std::fprintf(stderr, "vdh_demo: %s\n", connected.error().message.c_str());
        return 1;
    }
    nb::Session session = std::move(connected).value();
    Demo demo(session, options);

    const nb::OperatorId op = session.registerOperator(
        {.menu = nb::Menu::Algorithm,
         .label = "Voronoi / Delaunay / Hull",
         .kind = nb::OperatorKind::Algorithm,
         .description = "Voronoi diagram, Delaunay triangulation and lifted convex hull"});
    session.definePanel(op, nb::Panel()
                                .intSpinBox(kSitesSpinBox, "Sites", options.sites, 3, 2000)
                                .checkbox(kShowVoronoi, "Voronoi diagram", true)
                                .checkbox(kShowDelaunay, "Delaunay triangulation", true)
                                .checkbox(kShowHull, "Lifted convex hull", true)
                                .button(kReseedButton, "New random sites"));
    session.onWidget([&](const nb::WidgetEvent& event) {
        if (event.op != op)
            return;
        if (event.widget == kSitesSpinBox && std::holds_alternative<double>(event.value))
            demo.generate(static_cast<int>(std::get<double>(event.value)));
        else if (event.widget == kReseedButton)
            demo.reseed();
        else if (std::holds_alternative<bool>(event.value)) {
            const bool on = std::get<bool>(event.value);
            if (event.widget == kShowVoronoi)
                demo.show(demo.voronoiMesh(), on);
            else if (event.widget == kShowDelaunay)
                demo.show(demo.delaunayMesh(), on);
            else if (event.widget == kShowHull)
                demo.show(demo.hullMesh(), on);
        }
    });
    // An algorithm blocks the viewer's other operators until it finishes: popped, it does.
    session.onOperatorFinishRequest([&](const nb::OperatorFinishRequestEvent& event) {
        if (event.op == op)
            session.finishOperator(op);
    });
    session.onVertexEdited([&](const nb::VertexEditedEvent& event) { demo.moveSites(event); });
    session.log(
        "vdh_demo: change the sites in the panel of Algorithms > Voronoi / Delaunay / Hull");

    if (nb::Result<void> synced = session.trySync(); !synced) {
        std::fprintf(stderr, "vdh_demo: %s\n", synced.error().message.c_str());
        return 1;
    }
    if (!options.screenshotDir.empty())
        return saveScreenshots(session, options.screenshotDir);
    std::printf("vdh_demo: showing %d sites in the viewer at %s\n", options.sites,
                session.endpoint().c_str());
    while (options.wait && session.isConnected())
        session.processEvents(std::chrono::milliseconds{200});
    return 0;
}
