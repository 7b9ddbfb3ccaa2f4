#include "event_benchmark.h"

#include <poll.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "child_process.h"
#include "nb/session.h"
#include "raw_zmq_baseline.h"
#include "torus_mesh.h"
#include "viewer/core/viewer_core.h"

namespace nb::bench {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kMoveWidget = 1;
constexpr std::uint32_t kQuitWidget = 2;
constexpr const char* kHandlerLogPrefix = "handler_secs ";

// Runs the core's loop until `done()` or the deadline: waits on its poll fd (briefly, the
// fd is edge-triggered), drains input, ticks for heartbeats.
template <class Done>
bool pumpUntil(viewer::ViewerCore& core, Done done, std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    auto lastTick = Clock::now();
    while (!done()) {
        const auto now = Clock::now();
        if (now >= deadline)
            return false;
        if (now - lastTick > std::chrono::milliseconds(50)) {
            core.tick(now);
            lastTick = now;
        }
        pollfd fd{core.pollFd(), POLLIN, 0};
        ::poll(&fd, 1, 1);
        core.processIncoming();
    }
    return true;
}

}  // namespace

int runEventClient(const std::string& endpoint) {
    nb::ConnectOptions options;
    options.endpoint = endpoint;
    options.clientName = "nubuck-bench-events";
    options.connectTimeout = std::chrono::milliseconds(30000);
    options.reconnect = false;
    nb::Result<nb::Session> connected = nb::Session::tryConnect(options);
    if (!connected) {
        std::fprintf(stderr, "event-client: %s\n", connected.error().describe().c_str());
        return 1;
    }
    nb::Session session = std::move(connected).value();
    nb::Graph graph = TorusGrid::withVertices(1000).graph();
    const nb::MeshId mesh = session.createMesh(graph);
    nb::OperatorSpec spec;
    spec.label = "event round trip";
    const nb::OperatorId op = session.registerOperator(spec);
    nb::Panel panel;
    panel.decimalSpinBox(nb::WidgetId{kMoveWidget}, "x", 0.0, 0.0, 1e9, 1.0, 0)
        .button(nb::WidgetId{kQuitWidget}, "Quit");
    session.definePanel(op, panel);
    double handlerSecs = 0;
    int handled = 0;
    bool quit = false;
    session.onWidget([&](const nb::WidgetEvent& e) {
        if (e.op != op)
            return;
        if (e.widget.value() == kQuitWidget) {
            quit = true;
            return;
        }
        const auto start = Clock::now();
        const double* x = std::get_if<double>(&e.value);
        if (x == nullptr)
            return;
        graph.setPosition(nb::VertexId{0}, nb::Vec3{*x, 0.0, 0.0});
        session.updateMesh(mesh, graph);
        handlerSecs += std::chrono::duration<double>(Clock::now() - start).count();
        ++handled;
    });
    if (!session.trySync()) {
        return 1;
    }
    while (!quit) {
        session.processEvents(std::chrono::milliseconds(100));
        if (!session.isConnected())
            return 1;
    }
    session.logf("%s%.9f %d", kHandlerLogPrefix, handlerSecs, handled);
    return session.trySync() ? 0 : 1;
}

void runEventBenchmark(const BenchConfig& config, Report& report) {
    const char* name = "event_round_trip.ratio";
    const char* description = "viewer event -> client handler -> diff applied, / raw ping-pong";
    auto fail = [&](const std::string& why) {
        report.notMeasured(name, description, "x", GoalKind::AtMost, 2.0, why);
    };
    const testsupport::TempDir dir;
    viewer::ViewerCoreOptions options;
    options.endpoint = dir.endpoint("core");
    viewer::ViewerCore core(options);
    std::string error;
    if (!core.start(&error))
        return fail("viewer core: " + error);
    std::optional<testsupport::ChildProcess> client = testsupport::ChildProcess::spawn(
        {config.selfBinary, "--helper", "event-client", "--endpoint", options.endpoint});
    if (!client)
        return fail("cannot start the event client helper");

    const viewer::Mesh* mesh = nullptr;
    const bool ready = pumpUntil(
        core,
        [&] {
            if (core.panels().panels().empty() || core.world().meshes().empty())
                return false;
            mesh = core.world().meshes().begin()->second.get();
            return mesh->graph().vertexCount() > 0;
        },
        std::chrono::milliseconds(60000));
    if (!ready)
        return fail("the event client did not register its operator and mesh");
    const viewer::MeshKey meshKey = mesh->key();
    const viewer::OperatorKey op = core.panels().panels().begin()->first;

    std::vector<double> times;
    for (int i = 0; i < config.eventRoundTrips; ++i) {
        const double x = 1000.0 + i;
        const auto start = Clock::now();
        if (!core.sendEvent(viewer::WidgetEventData{op, kMoveWidget, x}, &error))
            return fail("sendEvent: " + error);
        const bool applied = pumpUntil(
            core,
            [&] {
                const viewer::Mesh* m = core.world().mesh(meshKey);
                if (m == nullptr)
                    return false;
                const viewer::Slot slot = m->graph().vertexSlot(viewer::VertexId{0});
                return slot != viewer::kNoSlot && m->graph().positions()[3 * slot] == x;
            },
            std::chrono::milliseconds(30000));
        if (!applied)
            return fail("round " + std::to_string(i) + ": the diff never arrived");
        times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    }
    core.sendEvent(viewer::WidgetEventData{op, kQuitWidget, {}}, &error);
    double handlerSecs = -1;
    int handled = 0;
    pumpUntil(
        core,
        [&] {
            for (const viewer::LogEntry& e : core.log().entries()) {
                if (e.text.rfind(kHandlerLogPrefix, 0) == 0) {
                    std::sscanf(e.text.c_str() + std::strlen(kHandlerLogPrefix), "%lf %d",
                                &handlerSecs, &handled);
                    return true;
                }
            }
            return false;
        },
        std::chrono::milliseconds(30000));
    client->wait(std::chrono::milliseconds(5000));
    core.stop();
    if (handlerSecs < 0 || handled <= 0)
        return fail("the event client did not report its handler time");

    const std::vector<double> raw = measureRawPingPongSecs(config.selfBinary, dir.endpoint("raw"),
                                                           32, config.eventRoundTrips, error);
    if (raw.empty())
        return fail("raw ping-pong: " + error);
    const double nubuckSecs = median(times);
    const double rawSecs = median(raw);
    const double handlerMean = handlerSecs / handled;

    Figure t;
    t.name = "event_round_trip.time";
    t.description = "widget event -> client handler -> one-vertex diff applied in the world";
    t.value = nubuckSecs;
    t.unit = "s";
    t.baselineName = "raw ZeroMQ ROUTER<->DEALER ping-pong over ipc, 32-byte frames";
    t.baseline = rawSecs;
    t.baselineUnit = "s";
    t.note = "median of " + std::to_string(times.size()) + "; handler's own time " +
             std::to_string(handlerMean * 1e6) + " us (mean)";
    report.add(t);
    Figure r;
    r.name = name;
    r.description = "(round trip - handler time) / raw ping-pong";
    r.value = (nubuckSecs - handlerMean) / rawSecs;
    r.unit = "x";
    r.baselineName = t.baselineName;
    r.baseline = rawSecs;
    r.baselineUnit = "s";
    r.goalKind = GoalKind::AtMost;
    r.goal = 2.0;
    r.note = "goal: round trip <= 2 x ping-pong + handler time";
    report.add(r);
}

}  // namespace nb::bench
