// preparata_hong: the merge step of Preparata and Hong's divide-and-conquer 3-D convex
// hull, watched one step at a time (the second example of the 2015 thesis). Two convex
// polyhedra, separated along x, are wrapped by a band of triangles; the viewer's Step
// (F10) examines the next candidate for the winning vertex or adds the next face, Next
// Phase goes on to the next phase (supporting line, wrap, remove hidden faces, done),
// Run (F5) finishes. The log explains every step with the exact orientation's sign.
//
//   preparata_hong [LEFT.geom RIGHT.geom | --selection | --full N [--seed S]]
//                  [--screenshots DIR] [--no-wait] [--no-animations]
//
// Without input it merges O'Rourke's wedge and box (wedge.geom, box.geom beside this
// file), whose shadow edges do not form a simple circuit. --selection merges the two
// meshes selected in the viewer, in world coordinates. --full N runs the whole
// divide-and-conquer algorithm on N random points, stepping through every leaf and
// merge. Before each merge its two inputs slide apart and back (--no-animations leaves
// that out). The result is checked against CGAL's convex_hull_3; a mismatch exits with
// status 3, input the merge cannot use with status 4 (and the reason).
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Random.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "convex_polyhedron.h"
#include "divide_and_conquer.h"
#include "geom_file.h"
#include "hull_check.h"
#include "hull_merge.h"
#include "merge_view.h"
#include "nb/nb.h"

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using Polyhedron = preparata_hong::ConvexPolyhedron<Kernel>;
using namespace preparata_hong;

struct Options {
    std::vector<std::string> files{PREPARATA_HONG_DATA_DIR "/wedge.geom",
                                   PREPARATA_HONG_DATA_DIR "/box.geom"};
    bool selection = false;
    int fullPoints = 0;
    unsigned seed = 5;
    std::string screenshotDir;
    bool wait = true;
    bool animations = true;
};

[[noreturn]] void usage() {
    std::fprintf(stderr,
                 "usage: preparata_hong [LEFT.geom RIGHT.geom | --selection | --full N [--seed "
                 "S]] [--screenshots DIR] [--no-wait] [--no-animations]\n");
    std::exit(2);
}

Options parseOptions(int argc, char** argv) {
    Options options;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        if (arg == "--selection") {
            options.selection = true;
        } else if (arg == "--full" && hasValue) {
            options.fullPoints = std::atoi(argv[++i]);
            if (options.fullPoints < 8 || options.fullPoints > 400) {
                std::fprintf(stderr, "preparata_hong: --full needs 8 to 400 points\n");
                std::exit(2);
            }
        } else if (arg == "--seed" && hasValue) {
            options.seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
        } else if (arg == "--screenshots" && hasValue) {
            options.screenshotDir = argv[++i];
            options.wait = false;
        } else if (arg == "--no-wait") {
            options.wait = false;
        } else if (arg == "--no-animations") {
            options.animations = false;
        } else if (!arg.empty() && arg[0] != '-') {
            files.push_back(arg);
        } else {
            usage();
        }
    }
    if (!files.empty()) {
        options.files = files;
    }
    return options;
}

// A rational from the viewer's exact text ("p/q") or, without one, the drawn double.
Kernel::FT coordinate(const std::optional<nb::ExactPoint3>& exact, int axis, double drawn) {
    Kernel::FT value = drawn;
    if (exact) {
        detail::parseRational((axis == 0   ? exact->x
                               : axis == 1 ? exact->y
                                           : exact->z)
                                  .text(),
                              value);
    }
    return value;
}

// The two meshes selected in the viewer as polyhedra in world coordinates (their world
// position and scale applied, as ApplyTransformation does).
nb::Result<std::vector<Polyhedron>> selectedPolyhedra(nb::Session& session) {
    nb::Result<nb::Selection> selection = session.trySelection();
    if (!selection) {
        return selection.error();
    }
    if (selection->entities.size() != 2) {
        return declined("select exactly two meshes (" + std::to_string(selection->entities.size()) +
                        " selected)");
    }
    nb::Result<nb::Snapshot> shot = session.trySnapshot(selection->entities);
    if (!shot) {
        return shot.error();
    }
    std::vector<Polyhedron> out;
    for (const nb::MeshSnapshot& mesh : shot->meshes) {
        const nb::Vec3 offset = mesh.properties.worldPosition.value_or(nb::Vec3{0, 0, 0});
        const nb::Vec3 scale = mesh.properties.worldScale.value_or(nb::Vec3{1, 1, 1});
        Polyhedron poly;
        std::vector<std::uint32_t> indexOf(mesh.graph.vertexIdBound());
        for (nb::VertexId v : mesh.graph.vertices()) {
            const nb::Vec3 d = mesh.graph.position(v);
            const auto e = mesh.graph.exactPosition(v);
            indexOf[v.value()] = static_cast<std::uint32_t>(poly.points.size());
            poly.points.emplace_back(coordinate(e, 0, d.x) * scale.x + offset.x,
                                     coordinate(e, 1, d.y) * scale.y + offset.y,
                                     coordinate(e, 2, d.z) * scale.z + offset.z);
        }
        for (nb::FaceId f : mesh.graph.faces()) {
            std::vector<std::uint32_t> face;
            for (nb::VertexId v : mesh.graph.faceVertices(f)) {
                face.push_back(indexOf[v.value()]);
            }
            poly.faces.push_back(std::move(face));
        }
        out.push_back(std::move(poly));
    }
    if (out.size() != 2) {
        return declined("the selection holds " + std::to_string(out.size()) +
                        " meshes, the merge needs two");
    }
    return out;
}

// The input pair, checked, left first; or why the merge declines it.
nb::Result<std::vector<Polyhedron>> inputPair(nb::Session& session, const Options& options) {
    std::vector<Polyhedron> pair;
    if (options.selection) {
        nb::Result<std::vector<Polyhedron>> selected = selectedPolyhedra(session);
        if (!selected) {
            return selected;
        }
        pair = std::move(selected).value();
    } else {
        if (options.files.size() != 2) {
            return declined("the merge needs two polyhedra, " +
                            std::to_string(options.files.size()) + " given");
        }
        for (const std::string& path : options.files) {
            nb::Result<Polyhedron> read = readGeomFile<Kernel>(path);
            if (!read) {
                return read.error();
            }
            pair.push_back(std::move(read).value());
        }
    }
    for (std::size_t k = 0; k < 2; ++k) {
        if (nb::Result<void> ok = checkConvexPolyhedron(
                pair[k], k == 0 ? "the left polyhedron" : "the right polyhedron");
            !ok) {
            return ok.error();
        }
    }
    if (!HullMerge<Kernel>::checkSeparated(pair[0], pair[1])) {
        std::swap(pair[0], pair[1]);  // given right to left
    }
    if (nb::Result<void> ok = HullMerge<Kernel>::checkSeparated(pair[0], pair[1]); !ok) {
        return ok.error();
    }
    return pair;
}

void screenshot(nb::Session& session, const std::string& dir, const std::string& name,
                const std::vector<Point>& points) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Point& p : points) {
        const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                             CGAL::to_double(p.z())};
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], c[k]);
            hi[k] = std::max(hi[k], c[k]);
        }
    }
    const nb::Vec3 centre{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    session.setCamera(
        {.eye = {centre.x + 0.9 * extent, centre.y - 1.6 * extent, centre.z + 1.0 * extent},
         .target = centre,
         .up = {0, 0, 1}});
    for (nb::ImageFormat format : {nb::ImageFormat::Png, nb::ImageFormat::Svg}) {
        const std::string path =
            dir + "/" + name + (format == nb::ImageFormat::Svg ? ".svg" : ".png");
        nb::Result<nb::Screenshot> shot =
            session.tryScreenshot({.width = 1200, .height = 900, .path = path, .format = format});
        if (!shot) {
            std::fprintf(stderr, "preparata_hong: screenshot %s failed: %s\n", path.c_str(),
                         shot.error().message.c_str());
            std::exit(1);
        }
        std::printf("preparata_hong: wrote %s\n", path.c_str());
    }
}

nb::Graph toGraph(const Polyhedron& poly) {
    nb::Graph graph;
    for (const Point& p : poly.points) {
        addPoint(graph, p);
    }
    for (const auto& face : poly.faces) {
        std::vector<nb::VertexId> cycle;
        for (std::uint32_t v : face) {
            cycle.push_back(nb::VertexId{v});
        }
        graph.addFace(cycle);
    }
    return graph;
}

std::vector<Point> randomPoints(int count, unsigned seed) {
    CGAL::Random random(seed);
    const Kernel::FT scale = 1000000;
    std::vector<Point> points;
    for (int i = 0; i < count; ++i) {
        auto c = [&] { return Kernel::FT(random.get_int(-1000000, 1000001)) / scale; };
        const Kernel::FT x = c(), y = c(), z = c();
        points.emplace_back(x, y, z);
    }
    return points;
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parseOptions(argc, argv);
    nb::Result<nb::Session> connected = nb::Session::tryConnect({.clientName = "preparata_hong"});
    if (!connected) {
        std::fprintf(stderr, "preparata_hong: %s\n", connected.error().message.c_str());
        return 1;
    }
    nb::Session session = std::move(connected).value();
    const nb::OperatorId op = session.registerOperator(
        {.menu = nb::Menu::Algorithm,
         .label = options.fullPoints ? "Preparata-Hong Hull" : "Merge",
         .kind = nb::OperatorKind::Algorithm,
         .description = "The merge step of Preparata and Hong's 3-D convex hull, step by step"});
    session.onOperatorFinishRequest([&](const nb::OperatorFinishRequestEvent& event) {
        if (event.op == op) {
            session.finishOperator(op);
        }
    });

    const bool screenshots = !options.screenshotDir.empty();
    MergeView<Kernel> view(session, !screenshots, options.animations);
    std::vector<Point> allPoints;
    int mergeCount = 0, mostLeftVisits = 0, mostRightVisits = 0;
    bool wrapShot = false;
    if (screenshots) {
        view.setStepHook([&](MergePhase phase, std::size_t bandFaces) {
            // The picture of the merge in action: the band half way round.
            if (!wrapShot && phase == MergePhase::Wrap && bandFaces == 6) {
                wrapShot = true;
                screenshot(session, options.screenshotDir, "preparata-hong-wrap", allPoints);
            }
        });
    }
    int leafCount = 0;
    bool leafAborted = false;
    nb::MeshId leafMesh;
    const MergeRunner<Kernel> runMerge = [&](const Polyhedron& left,
                                             const Polyhedron& right) -> nb::Result<Polyhedron> {
        HullMerge<Kernel> merge(left, right);
        ++mergeCount;
        if (leafCount > 0) {
            session.setVisible(leafMesh, false);  // the merge shows its inputs itself
        }
        view.begin(merge, options.fullPoints
                              ? "merge " + std::to_string(mergeCount) + " (" +
                                    std::to_string(merge.points().size()) + " points)"
                              : std::string("merge"));
        view.showInputs(left, right);
        nb::Result<Polyhedron> hull = merge.run(view);
        if (hull) {
            if (nb::Result<void> same = compareWithConvexHull3(*hull, merge.points()); !same) {
                return same.error();
            }
            mostLeftVisits = merge.mostShadowVisits(Side::Left);
            mostRightVisits = merge.mostShadowVisits(Side::Right);
            session.logf(
                "preparata_hong: the shadow edges visited most often: %d times on the "
                "left, %d times on the right",
                mostLeftVisits, mostRightVisits);
        }
        return hull;
    };

    // A leaf of the recursion: its hull, found by testing every triangle, is one step.
    const LeafRunner<Kernel> showLeaf = [&](const Polyhedron& leaf) -> nb::Result<void> {
        if (leafCount++ == 0) {
            leafMesh = session.createMesh({.name = "Leaf hull",
                                           .renderMode = nb::RenderMode::All,
                                           .defaultFaceColor = nb::Color{0.9f, 0.9f, 0.6f, 1.0f}});
        }
        session.updateMesh(leafMesh, toGraph(leaf));
        session.setVisible(leafMesh, true);
        const std::string line =
            "preparata_hong recurse: leaf " + std::to_string(leafCount) + ", the hull of " +
            std::to_string(leaf.points.size()) +
            " points by testing every triangle: " + std::to_string(leaf.faces.size()) + " faces";
        session.log(line);
        if (!screenshots) {
            nb::Result<nb::StepMode> answer =
                session.tryStep({"recurse", line, std::uint32_t(leafCount)});
            if (!answer || *answer == nb::StepMode::Abort) {
                leafAborted = true;
                return declined("the recursion was stopped");
            }
        }
        return {};
    };

    nb::Result<Polyhedron> hull = declined("no input");
    if (options.fullPoints) {
        allPoints = randomPoints(options.fullPoints, options.seed);
        hull = divideAndConquerHull<Kernel>(allPoints, runMerge, showLeaf);
        if (leafCount > 0) {
            session.setVisible(leafMesh, false);
        }
    } else {
        nb::Result<std::vector<Polyhedron>> pair = inputPair(session, options);
        if (!pair) {
            session.declineOperator(op, pair.error().message);
            session.log("preparata_hong: declined: " + pair.error().message, nb::LogLevel::Warning);
            (void)session.trySync();
            std::fprintf(stderr, "preparata_hong: declined: %s\n", pair.error().message.c_str());
            return 4;
        }
        allPoints = (*pair)[0].points;
        allPoints.insert(allPoints.end(), (*pair)[1].points.begin(), (*pair)[1].points.end());
        hull = runMerge((*pair)[0], (*pair)[1]);
    }
    if (!view.going() || leafAborted) {
        std::printf("preparata_hong: aborted\n");
        return 0;
    }
    if (!hull) {
        const bool mismatch = hull.error().code == nb::ErrorCode::Internal;
        session.log("preparata_hong: " + hull.error().message, nb::LogLevel::Error);
        (void)session.trySync();
        std::fprintf(stderr, "preparata_hong: %s\n", hull.error().message.c_str());
        return mismatch ? 3 : 4;
    }
    // The result, as one mesh in place of the pieces.
    nb::Graph result = toGraph(*hull);
    const nb::MeshId resultMesh =
        session.createMesh({.name = "Merged hull",
                            .renderMode = nb::RenderMode::Edges | nb::RenderMode::Vertices,
                            .defaultEdgeColor = nb::Color{0.1f, 0.1f, 0.15f, 1.0f},
                            .defaultVertexSize = 5.0f});
    session.updateMesh(resultMesh, result);
    session.logf("preparata_hong: hull of %zu vertices and %zu faces equals CGAL's convex_hull_3",
                 hull->points.size(), hull->faces.size());
    if (nb::Result<void> synced = session.trySync(); !synced) {
        std::fprintf(stderr, "preparata_hong: %s\n", synced.error().message.c_str());
        return 1;
    }
    std::printf(
        "preparata_hong: %d leaves, %d merge(s); hull of %zu vertices, %zu faces equals "
        "CGAL's convex_hull_3; most visited shadow edges: left %d, right %d\n",
        leafCount, mergeCount, hull->points.size(), hull->faces.size(), mostLeftVisits,
        mostRightVisits);
    if (screenshots) {
        screenshot(session, options.screenshotDir, "preparata-hong-hull", allPoints);
        return 0;
    }
    while (options.wait && session.isConnected()) {
        session.processEvents(std::chrono::milliseconds{200});
    }
    return 0;
}
