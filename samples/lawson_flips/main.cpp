// lawson_flips: the 2-D Delaunay triangulation by Lawson's edge flips, watched over the
// lifting map (the bruteforce Delaunay plugin of the 2015 tool). It starts from an
// arbitrary triangulation of the points (CGAL's plain Triangulation_2, points inserted
// by increasing x: a fan of slivers), shows the points lifted onto the paraboloid
// z = x^2 + y^2 beside it, and flips one illegal edge per step: first the illegal edge
// is red and the tetrahedron of its four lifted points is shown with the edge on top,
// then the flipped edge comes in red and blends to green (an animation of 0.3 s), on
// the bottom of the tetrahedron. Phases: initial
// triangulation, flips, done; the result is checked against CGAL's
// Delaunay_triangulation_2 (status 3 when they differ).
//
//   lawson_flips [--points N] [--seed S | --selection] [--screenshots DIR] [--no-wait]
//                [--no-animations]
//
// --selection triangulates the vertices of the mesh selected in the viewer (their x and
// y in world coordinates) instead of N random points.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "flip_view.h"
#include "lawson_flips.h"
#include "nb/nb.h"

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Triangulation = CGAL::Triangulation_2<Kernel, Tds>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Flipper = lawson_flips::LawsonFlips<Triangulation>;
using EdgeSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;
using FlipView = lawson_flips::FlipView<Triangulation>;
using lawson_flips::edgeKey;
using lawson_flips::kFlippedColor;
using lawson_flips::kIllegalColor;

struct Options {
    int points = 30;
    unsigned seed = 11;
    bool selection = false;
    std::string screenshotDir;
    bool wait = true;
    bool animations = true;
};

// How long the flipped edge takes to blend from red to green.
constexpr double kFlipBlendSecs = 0.3;

Options parseOptions(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        if (arg == "--points" && hasValue) {
            options.points = std::atoi(argv[++i]);
        } else if (arg == "--seed" && hasValue) {
            options.seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
        } else if (arg == "--selection") {
            options.selection = true;
        } else if (arg == "--screenshots" && hasValue) {
            options.screenshotDir = argv[++i];
            options.wait = false;
        } else if (arg == "--no-wait") {
            options.wait = false;
        } else if (arg == "--no-animations") {
            options.animations = false;
        } else {
            std::fprintf(stderr,
                         "usage: lawson_flips [--points N] [--seed S | --selection] "
                         "[--screenshots DIR] [--no-wait] [--no-animations]\n");
            std::exit(2);
        }
    }
    if (options.points < 3 || options.points > 2000) {
        std::fprintf(stderr, "lawson_flips: --points must be between 3 and 2000\n");
        std::exit(2);
    }
    return options;
}

template <class T>
EdgeSet finiteEdges(const T& triangulation) {
    EdgeSet edges;
    for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e) {
        edges.insert(edgeKey(e->first->vertex(T::ccw(e->second))->info(),
                             e->first->vertex(T::cw(e->second))->info()));
    }
    return edges;
}

std::vector<Point> randomPoints(int count, unsigned seed) {
    CGAL::Random random(seed);
    std::vector<Point> points;
    const Kernel::FT scale = 1000000;
    for (int i = 0; i < count; ++i) {
        const Kernel::FT x = Kernel::FT(random.get_int(-1000000, 1000001)) / scale;
        const Kernel::FT y = Kernel::FT(random.get_int(-1000000, 1000001)) / scale;
        points.emplace_back(x, y);
    }
    return points;
}

// The vertices of the one selected mesh, in world x and y.
nb::Result<std::vector<Point>> selectedPoints(nb::Session& session) {
    nb::Result<nb::Selection> selection = session.trySelection();
    if (!selection) {
        return selection.error();
    }
    if (selection->entities.size() != 1) {
        return nb::Error{nb::ErrorCode::InvalidArgument, "select one mesh", {}, 0};
    }
    nb::Result<nb::Snapshot> shot = session.trySnapshot(selection->entities);
    if (!shot || shot->meshes.size() != 1) {
        return nb::Error{nb::ErrorCode::InvalidArgument, "the selection is not a mesh", {}, 0};
    }
    const nb::MeshSnapshot& mesh = shot->meshes[0];
    const nb::Vec3 offset = mesh.properties.worldPosition.value_or(nb::Vec3{0, 0, 0});
    std::vector<Point> points;
    for (nb::VertexId v : mesh.graph.vertices()) {
        const nb::Vec3 p = mesh.graph.position(v);
        points.emplace_back(Kernel::FT(p.x) + offset.x, Kernel::FT(p.y) + offset.y);
    }
    return points;
}

int saveScreenshot(nb::Session& session, const std::string& dir, const std::string& name) {
    session.setCamera({.eye = {1.3, -4.2, 3.6}, .target = {1.3, 0, 0.5}, .up = {0, 0, 1}});
    for (nb::ImageFormat format : {nb::ImageFormat::Png, nb::ImageFormat::Svg}) {
        const std::string path =
            dir + "/" + name + (format == nb::ImageFormat::Svg ? ".svg" : ".png");
        nb::Result<nb::Screenshot> shot =
            session.tryScreenshot({.width = 1200, .height = 900, .path = path, .format = format});
        if (!shot) {
            std::fprintf(stderr, "lawson_flips: screenshot %s failed: %s\n", path.c_str(),
                         shot.error().message.c_str());
            return 1;
        }
        std::printf("lawson_flips: wrote %s\n", path.c_str());
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parseOptions(argc, argv);
    nb::Result<nb::Session> connected = nb::Session::tryConnect({.clientName = "lawson_flips"});
    if (!connected) {
        std::fprintf(stderr, "lawson_flips: %s\n", connected.error().message.c_str());
        return 1;
    }
    nb::Session session = std::move(connected).value();
    const nb::OperatorId op = session.registerOperator(
        {.menu = nb::Menu::Algorithm,
         .label = "Lawson Flips",
         .kind = nb::OperatorKind::Algorithm,
         .description = "2-D Delaunay triangulation by edge flips, over the lifting map"});
    session.onOperatorFinishRequest([&](const nb::OperatorFinishRequestEvent& event) {
        if (event.op == op) {
            session.finishOperator(op);
        }
    });

    std::vector<Point> points;
    if (options.selection) {
        nb::Result<std::vector<Point>> selected = selectedPoints(session);
        if (!selected || selected->size() < 3) {
            const std::string reason = selected ? "fewer than 3 points" : selected.error().message;
            session.declineOperator(op, reason);
            (void)session.trySync();
            std::fprintf(stderr, "lawson_flips: declined: %s\n", reason.c_str());
            return 4;
        }
        points = std::move(selected).value();
    } else {
        points = randomPoints(options.points, options.seed);
    }

    // Any triangulation will do; inserted by increasing x, each point sees the hull and
    // fans out to it, which leaves many illegal edges.
    std::vector<std::uint32_t> order(points.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return points[a] < points[b]; });
    Triangulation triangulation;
    for (std::uint32_t i : order) {
        const auto v = triangulation.insert(points[i]);
        v->info() = i;
    }
    const bool pauses = options.screenshotDir.empty();
    FlipView view(session, points, pauses, options.animations);
    view.show(triangulation, std::nullopt, kIllegalColor, std::nullopt);
    bool going =
        view.step("initial triangulation", std::to_string(points.size()) + " points, " +
                                               std::to_string(triangulation.number_of_faces()) +
                                               " triangles, inserted by increasing x");

    Flipper flipper(triangulation);
    while (going) {
        const std::optional<Flipper::IllegalEdge> edge = flipper.nextIllegalEdge();
        if (!edge) {
            break;
        }
        const std::string n = std::to_string(flipper.flips() + 1);
        const std::array<std::uint32_t, 4> quad{edge->a, edge->b, edge->c, edge->d};
        view.show(triangulation, edgeKey(edge->a, edge->b), kIllegalColor, quad);
        going = view.step(
            "flips", "flip " + n + ": edge " + std::to_string(edge->a) + "-" +
                         std::to_string(edge->b) + " is illegal: point " + std::to_string(edge->d) +
                         " lies inside the circumcircle of triangle " + std::to_string(edge->a) +
                         "-" + std::to_string(edge->b) + "-" + std::to_string(edge->c) +
                         " (side_of_oriented_circle = +1); lifted, it lies below "
                         "that triangle's plane");
        if (!going) {
            break;
        }
        if (!pauses && flipper.flips() == 2 &&
            saveScreenshot(session, options.screenshotDir, "lawson-flips-flip") != 0) {
            return 1;
        }
        flipper.flip(*edge);
        const std::array<std::uint32_t, 4> flipped{edge->a, edge->b, edge->c, edge->d};
        // The new edge comes in with the illegal one's colour and blends to its own.
        view.show(triangulation, edgeKey(edge->c, edge->d), kIllegalColor, flipped);
        view.blendEdge(edgeKey(edge->c, edge->d), kFlippedColor, kFlipBlendSecs);
        view.show(triangulation, edgeKey(edge->c, edge->d), kFlippedColor, flipped);
        going = view.step("flips", "flip " + n + ": " + std::to_string(edge->a) + "-" +
                                       std::to_string(edge->b) + " replaced by " +
                                       std::to_string(edge->c) + "-" + std::to_string(edge->d) +
                                       ", the lower two faces of the lifted tetrahedron");
    }
    if (!going) {
        std::printf("lawson_flips: aborted\n");
        return 0;
    }
    view.show(triangulation, std::nullopt, kIllegalColor, std::nullopt);

    Delaunay delaunay;
    for (std::uint32_t i = 0; i < points.size(); ++i) {
        delaunay.insert(points[i])->info() = i;
    }
    const bool same = finiteEdges(delaunay) == finiteEdges(triangulation);
    view.step("done", std::to_string(flipper.flips()) + " flips; the triangulation " +
                          (same ? "equals" : "DIFFERS FROM") + " CGAL's Delaunay_triangulation_2");
    if (nb::Result<void> synced = session.trySync(); !synced) {
        std::fprintf(stderr, "lawson_flips: %s\n", synced.error().message.c_str());
        return 1;
    }
    if (!same) {
        std::fprintf(stderr,
                     "lawson_flips: the result differs from CGAL's Delaunay_triangulation_2\n");
        return 3;
    }
    std::printf("lawson_flips: %zu flips; %zu triangles equal CGAL's Delaunay_triangulation_2\n",
                flipper.flips(), triangulation.number_of_faces());
    if (!options.screenshotDir.empty()) {
        return saveScreenshot(session, options.screenshotDir, "lawson-flips-done");
    }
    while (options.wait && session.isConnected()) {
        session.processEvents(std::chrono::milliseconds{200});
    }
    return 0;
}
