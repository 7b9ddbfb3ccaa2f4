#include "operator_benchmark.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <poll.h>

#include "child_process.h"
#include "nb/session.h"
#include "viewer/core/viewer_core.h"

#ifdef NUBUCK_BENCH_OPERATORS
#include "nb/ops/algorithms.h"
#include "nb/ops/operator_ids.h"
#include "nb/ops/operator_paths.h"
#endif

namespace nb::bench {
namespace {

using Clock = std::chrono::steady_clock;
using viewer::MeshKey;
using viewer::OperatorKey;
using viewer::ViewerCore;

constexpr const char* kPointsName = "operators.random_points_overhead";
constexpr const char* kHullName = "operators.convex_hull_overhead";
constexpr const char* kPointsDescription =
    "spin box -> world with N random points / bare CGAL generator";
constexpr const char* kHullDescription =
    "Convex Hull of N points invoked -> hull in world / bare CGAL hull";

void notMeasured(Report& report, const std::string& why) {
    report.notMeasured(kPointsName, kPointsDescription, "x", GoalKind::AtMost, 1.3, why);
    report.notMeasured(kHullName, kHullDescription, "x", GoalKind::AtMost, 1.3, why);
}

#ifdef NUBUCK_BENCH_OPERATORS

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

// Runs `work` `repeats` times and returns the median seconds.
double medianSeconds(int repeats, const std::function<void()>& work) {
    std::vector<double> times;
    for (int i = 0; i < repeats; ++i) {
        const auto start = Clock::now();
        work();
        times.push_back(secondsSince(start));
    }
    return median(times);
}

Figure overheadFigure(const char* name, const char* description, double seconds,
                      std::string baselineName, double baselineSeconds, std::string note) {
    Figure f;
    f.name = name;
    f.description = description;
    f.value = seconds / baselineSeconds;
    f.unit = "x";
    f.baselineName = std::move(baselineName);
    f.baseline = baselineSeconds * 1e3;
    f.baselineUnit = "ms";
    f.goalKind = GoalKind::AtMost;
    f.goal = 1.3;
    f.note = std::move(note);
    return f;
}

// The viewer core with the operator host connected to it.
class OperatorRig {
public:
    bool start(const BenchConfig& config, std::string& error) {
        viewer::ViewerCoreOptions options;
        options.endpoint = _dir.endpoint("v");
        _core = std::make_unique<ViewerCore>(options);
        if (!_core->start(&error)) {
            return false;
        }
        _host = testsupport::ChildProcess::spawn({config.operatorsBinary},
                                                 {"NUBUCK_VIEWER=" + _core->endpoint()});
        if (!_host) {
            error = "cannot start " + config.operatorsBinary;
            return false;
        }
        if (!pumpUntil([&] { return _core->operators().operators().size() >= 7; }, 30.0)) {
            error = "the operator host registered no operators within 30 s";
            return false;
        }
        return true;
    }

    ViewerCore& core() { return *_core; }

    std::optional<OperatorKey> operatorNamed(const std::string& label) const {
        for (const auto& [key, spec] : _core->operators().operators()) {
            if (spec.label == label) {
                return key;
            }
        }
        return std::nullopt;
    }

    // Runs the core (frames in, heartbeats) until `done` or `timeoutSeconds`.
    bool pumpUntil(const std::function<bool()>& done, double timeoutSeconds) {
        const auto start = Clock::now();
        auto lastTick = start;
        while (!done()) {
            const auto now = Clock::now();
            if (secondsSince(start) > timeoutSeconds) {
                return false;
            }
            if (now - lastTick > std::chrono::milliseconds(50)) {
                _core->tick(now);
                lastTick = now;
            }
            _core->processIncoming();
            if (!done()) {
                // Sleep until the socket has news (or 1 ms): the operator host needs the CPU.
                pollfd fd{_core->pollFd(), POLLIN, 0};
                ::poll(&fd, 1, 1);
            }
        }
        return true;
    }

    // The mesh the operator host shows with exactly `count` live vertices.
    std::optional<MeshKey> meshWithVertices(std::size_t count) const {
        for (const auto& [key, mesh] : _core->world().meshes()) {
            if (mesh->graph().vertexCount() == count && mesh->graph().faceCount() == 0) {
                return key;
            }
        }
        return std::nullopt;
    }

private:
    testsupport::TempDir _dir;
    std::unique_ptr<ViewerCore> _core;
    std::optional<testsupport::ChildProcess> _host;
};

// What an operator asks for before it can compute: the selection and the world snapshot,
// timed from a libnbclient session (in a worker thread, while this thread runs the core),
// median of `repeats` in one session, as the operator asks them on every invoke.
// Nothing, with the reason in `why`, unless the snapshot holds the `points`-vertex mesh.
std::optional<double> selectionAndSnapshotSeconds(OperatorRig& rig, std::size_t points, int repeats,
                                                  std::string& why) {
    std::atomic<bool> done{false};
    std::optional<double> seconds;
    const std::string endpoint = rig.core().endpoint();
    std::thread worker([&] {
        nb::ConnectOptions options;
        options.endpoint = endpoint;
        options.clientName = "nubuck-bench-snapshot";
        options.reconnect = false;
        options.requestTimeout = std::chrono::milliseconds(120000);
        auto session = nb::Session::tryConnect(options);
        if (!session) {
            why = session.error().describe();
        } else {
            std::vector<double> times;
            for (int i = 0; i < repeats && why.empty(); ++i) {
                const auto start = Clock::now();
                // What the operator asks: the selection, then a snapshot of the selected meshes.
                const auto selection = session.value().trySelection();
                nb::Result<nb::Snapshot> snapshot =
                    selection.ok() ? session.value().trySnapshot(selection.value().entities)
                                   : nb::Result<nb::Snapshot>(selection.error());
                times.push_back(secondsSince(start));
                if (!snapshot) {
                    why = snapshot.error().describe();
                } else if (std::none_of(snapshot.value().meshes.begin(),
                                        snapshot.value().meshes.end(), [&](const auto& mesh) {
                                            return mesh.graph.vertexCount() == points;
                                        })) {
                    why = "the snapshot has no mesh of " + std::to_string(points) + " vertices";
                }
            }
            if (why.empty()) {
                seconds = median(times);
            }
        }
        done = true;
    });
    rig.pumpUntil([&] { return done.load(); }, 180.0);
    worker.join();
    return seconds;
}

struct Sizes {
    std::size_t points = 10000;
    std::size_t hullPoints = 100000;
    int repeats = 7;
};

void sendCount(ViewerCore& core, OperatorKey op, std::size_t count) {
    core.sendEvent(viewer::WidgetEventData{op, ops::widgets::kPointsCount, double(count)});
}

void measure(const BenchConfig& config, Report& report) {
    Sizes sizes;
    if (config.sizeName == "small") {
        sizes = {2000, 10000, 3};
    }
    auto fail = [&](const std::string& why) { notMeasured(report, why); };
    OperatorRig rig;
    std::string error;
    if (!rig.start(config, error)) {
        return fail(error);
    }
    ViewerCore& core = rig.core();
    const auto points = rig.operatorNamed("Random Points");
    const auto hull = rig.operatorNamed("Convex Hull");
    if (!points || !hull) {
        return fail("the operator host did not register Random Points and Convex Hull");
    }
    core.sendEvent(viewer::OperatorInvokedEvent{*points});
    if (!rig.pumpUntil([&] { return !core.world().meshes().empty(); }, 30.0)) {
        return fail("Random Points showed nothing within 30 s");
    }
    // Points in the cube, like the bare generator (and a hull of few vertices).
    core.sendEvent(viewer::WidgetEventData{*points, ops::widgets::kPointsDomain,
                                           std::uint32_t(ops::PointDomain::Box)});

    // Spin box -> world: from the widget event to the world holding N points; each run
    // first goes to N / 2 (not timed).
    std::vector<double> times;
    for (int i = 0; i < sizes.repeats; ++i) {
        sendCount(core, *points, sizes.points / 2);
        if (!rig.pumpUntil([&] { return rig.meshWithVertices(sizes.points / 2).has_value(); },
                           60.0)) {
            return fail("the world never showed " + std::to_string(sizes.points / 2) + " points");
        }
        const auto start = Clock::now();
        sendCount(core, *points, sizes.points);
        if (!rig.pumpUntil([&] { return rig.meshWithVertices(sizes.points).has_value(); }, 60.0)) {
            return fail("the world never showed " + std::to_string(sizes.points) + " points");
        }
        times.push_back(secondsSince(start));
    }
    const double pointsSeconds = median(times);
    double sink = 0.0;
    const double bareGenerator = medianSeconds(sizes.repeats, [&] {
        sink += ops::bareCgalRandomPointsInCube(sizes.points, std::uint64_t(sink) + 1);
    });
    // The operator's own part of the timed change: drawing the N points and bringing the
    // graph it keeps from N/2 to N points (one graph throughout, like the operator's).
    std::vector<double> pathTimes;
    ops::PointGraph kept;
    const auto params = [&](std::size_t count) {
        return ops::RandomPointsParams{ops::PointDomain::Box, std::int64_t(count), 1.0, 1};
    };
    for (int i = 0; i < sizes.repeats; ++i) {
        ops::randomPointsInto(params(sizes.points / 2), kept);
        const auto start = Clock::now();
        ops::randomPointsInto(params(sizes.points), kept);
        pathTimes.push_back(secondsSince(start));
        sink += double(kept.graph().vertexCount());
    }
    const double pointsPath = median(pathTimes);
    char note[768];
    std::snprintf(note, sizeof note,
                  "N = %zu (from N/2: the first N/2 points stay, N/2 are added), median of %d: "
                  "spin box -> world %.2f ms; of that, the operator's drawing of the N points "
                  "and update of its graph %.2f ms; bare CGAL %.3f ms",
                  sizes.points, sizes.repeats, pointsSeconds * 1e3, pointsPath * 1e3,
                  bareGenerator * 1e3);
    report.add(overheadFigure(kPointsName, kPointsDescription, pointsSeconds,
                              "CGAL Random_points_in_cube_3", bareGenerator, note));

    // Convex Hull of the selected N points: from the invoke to the hull in the world.
    sendCount(core, *points, sizes.hullPoints);
    std::optional<MeshKey> input;
    if (!rig.pumpUntil([&] { return (input = rig.meshWithVertices(sizes.hullPoints)).has_value(); },
                       120.0)) {
        return fail("the world never showed " + std::to_string(sizes.hullPoints) + " points");
    }
    core.world().clearEntitySelection();
    core.world().setEntitySelected(viewer::EntityKey::mesh(*input), true);
    core.sendEvent(viewer::SelectionChangedEvent{});
    // The same doubles the world holds, for the bare hull and the operator's path.
    ops::PointSet set;
    nb::Graph graph;
    const viewer::MeshGraph& world = core.world().mesh(*input)->graph();
    for (viewer::Slot s = 0; s < world.vertexSlotCount(); ++s) {
        if (world.vertexStates()[s] & viewer::kStateAlive) {
            const auto p = world.positions().subspan(3 * s, 3);
            set.positions.push_back({p[0], p[1], p[2]});
            graph.addVertex(nb::Vec3{p[0], p[1], p[2]});
        }
    }
    // Invokes and bare hulls alternate, so a burst of load on the machine hits both alike.
    const int hullRepeats = std::max(1, sizes.repeats - 2);
    std::size_t hullVertices = 0;
    std::vector<double> bareTimes;
    times.clear();
    for (int i = 0; i < hullRepeats; ++i) {
        // Each invoke replaces the previous hull mesh: wait for a revision after the invoke.
        const std::uint64_t before = core.world().revision();
        const auto start = Clock::now();
        core.sendEvent(viewer::OperatorInvokedEvent{*hull});
        const bool shown = rig.pumpUntil(
            [&] {
                for (const auto& [key, mesh] : core.world().meshes()) {
                    if (key != *input && mesh->graph().faceCount() > 0 &&
                        mesh->revision() > before) {
                        return true;
                    }
                }
                return false;
            },
            300.0);
        if (!shown) {
            return fail("Convex Hull showed no hull within 300 s");
        }
        times.push_back(secondsSince(start));
        const auto bareStart = Clock::now();
        hullVertices = ops::bareCgalHull(set);
        bareTimes.push_back(secondsSince(bareStart));
    }
    const double hullSeconds = median(times);
    const double bareHull = median(bareTimes);
    const double hullPath = medianSeconds(
        hullRepeats, [&] { sink += double(ops::hullOperatorPath(graph).vertexCount()); });
    std::string why;
    const auto query = selectionAndSnapshotSeconds(rig, set.size(), hullRepeats, why);
    const std::string queryText = query ? std::to_string(int(std::lround(*query * 1e3))) + " ms"
                                        : "(not measured: " + why + ")";
    std::snprintf(
        note, sizeof note,
        "N = %zu (%zu hull vertices), median of %d: invoke -> hull in world %.1f ms; "
        "of that, the selection + world snapshot queries the operator makes %s "
        "and its own path (input, exact hull, merged faces, graph; timed in this process) "
        "%.1f ms; bare CGAL %.1f ms",
        set.size(), hullVertices, hullRepeats, hullSeconds * 1e3, queryText.c_str(), hullPath * 1e3,
        bareHull * 1e3);
    report.add(overheadFigure(kHullName, kHullDescription, hullSeconds,
                              "CGAL convex_hull_3 (Epeck)", bareHull, note));
    [[maybe_unused]] static volatile double observed;  // keeps the timed work from being elided
    observed = sink;
}

#endif  // NUBUCK_BENCH_OPERATORS

}  // namespace

void runOperatorBenchmarks(const BenchConfig& config, Report& report) {
#ifdef NUBUCK_BENCH_OPERATORS
    if (!std::filesystem::exists(config.operatorsBinary)) {
        return notMeasured(report, "no operator host binary (" + config.operatorsBinary + ")");
    }
    measure(config, report);
#else
    (void)config;
    notMeasured(report, "this build has no operator host");
#endif
}

}  // namespace nb::bench
