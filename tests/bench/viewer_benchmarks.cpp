#include "viewer_benchmarks.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>

#include "child_process.h"
#include "nb/session.h"
#include "nb/testing.h"
#include "raw_zmq_baseline.h"
#include "torus_mesh.h"
#include "viewer/render/egl_headless_context.h"
#include "viewer/render/frame_timing.h"

namespace nb::bench {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// A running viewer process and a session connected to it.
struct ViewerUnderTest {
    testsupport::TempDir dir;
    std::optional<testsupport::ChildProcess> process;
    nb::Session session;
    std::string error;

    // `headless` false: the viewer's main window on the display of $DISPLAY.
    bool start(const BenchConfig& config, bool headless = true) {
        const std::string endpoint = dir.endpoint("v");
        std::vector<std::string> command = {config.viewerBinary, "--no-operators", "--quiet",
                                            "--listen", endpoint};
        if (headless)
            command.insert(command.begin() + 1, "--headless");
        process = testsupport::ChildProcess::spawn(command);
        if (!process) {
            error = "cannot start the viewer " + config.viewerBinary;
            return false;
        }
        nb::ConnectOptions options;
        options.endpoint = endpoint;
        options.clientName = "nubuck-bench";
        options.connectTimeout = std::chrono::milliseconds(30000);
        // A million-vertex graph on a loaded two-core machine takes a while to apply.
        options.requestTimeout = std::chrono::milliseconds(120000);
        options.reconnect = false;
        // The viewer sends due heartbeats between the frames of a long backlog, but not
        // while it renders one screenshot of a million triangles (on a loaded machine,
        // longer than the default 3 s), so the memory figure's session would give up.
        // Liveness is not what is measured here.
        options.heartbeatTimeout = std::chrono::milliseconds(60000);
        options.errorHandler = [this](const nb::Error& e) {
            if (error.empty())
                error = e.describe();
        };
        nb::Result<nb::Session> connected = nb::Session::tryConnect(options);
        if (!connected) {
            error = "cannot connect to the viewer: " + connected.error().describe();
            return false;
        }
        session = std::move(connected).value();
        return true;
    }

    // Bytes a lone SyncQuery puts on the wire (to subtract from "update + sync").
    std::optional<std::uint64_t> syncBytes() {
        const std::uint64_t before = session.stats().bytesSent;
        if (!sync())
            return std::nullopt;
        return session.stats().bytesSent - before;
    }

    bool sync() {
        const nb::Result<void> r = session.trySync();
        if (!r && error.empty())
            error = "sync failed: " + r.error().describe();
        return r.ok();
    }
};

// A value beside its baseline, without a goal.
Figure plainFigure(std::string name, std::string description, double value, std::string unit,
                   std::string baselineName, double baseline, std::string baselineUnit,
                   std::string note) {
    Figure f;
    f.name = std::move(name);
    f.description = std::move(description);
    f.value = value;
    f.unit = std::move(unit);
    f.baselineName = std::move(baselineName);
    f.baseline = baseline;
    f.baselineUnit = std::move(baselineUnit);
    f.note = std::move(note);
    return f;
}

Figure ratioFigure(std::string name, std::string description, double value,
                   std::string baselineName, double baseline, std::string baselineUnit,
                   GoalKind kind, double goal, std::string note) {
    Figure f =
        plainFigure(std::move(name), std::move(description), value, "x", std::move(baselineName),
                    baseline, std::move(baselineUnit), std::move(note));
    f.goalKind = kind;
    f.goal = goal;
    return f;
}

void fullGraph(const BenchConfig& config, ViewerUnderTest& viewer, Report& report) {
    const TorusGrid grid = TorusGrid::withVertices(config.graphVertices);
    nb::Graph graph = grid.graph();
    const std::size_t rawBytes = nb::testing::rawPayloadBytes(graph);
    const char* names[] = {"full_graph.client_to_world", "full_graph.throughput_ratio",
                           "full_graph.wire_bytes", "full_graph.wire_ratio"};
    auto fail = [&](const std::string& why) {
        report.notMeasured(names[1], "full graph, client call to applied in the world", "x",
                           GoalKind::AtLeast, 0.7, why);
        report.notMeasured(names[3], "wire bytes of the full graph / raw payload", "x",
                           GoalKind::AtMost, 1.15, why);
    };
    const std::optional<std::uint64_t> syncBytes = viewer.syncBytes();
    if (!syncBytes)
        return fail(viewer.error);

    std::vector<double> times;
    std::vector<double> callTimes;  // until tryUpdateMesh returned (encoded and queued)
    std::uint64_t wireBytes = 0;
    for (int r = 0; r < config.graphRepeats; ++r) {
        const nb::MeshId mesh = viewer.session.createMesh();
        if (!viewer.sync())
            return fail(viewer.error);
        const std::uint64_t before = viewer.session.stats().bytesSent;
        const auto start = Clock::now();
        const nb::Result<nb::UpdateStats> update = viewer.session.tryUpdateMesh(mesh, graph);
        if (!update)
            return fail("updateMesh failed: " + update.error().describe());
        callTimes.push_back(secondsSince(start));
        if (!viewer.sync())
            return fail(viewer.error);
        times.push_back(secondsSince(start));
        const std::uint64_t bytes = viewer.session.stats().bytesSent - before - *syncBytes;
        // Every repeat goes to a new mesh, so each must carry the whole graph.
        if (bytes < rawBytes / 2)
            return fail("repeat " + std::to_string(r) + " sent only " + std::to_string(bytes) +
                        " bytes for a new mesh");
        wireBytes = bytes;
        viewer.session.destroy(mesh);
        if (!viewer.sync())
            return fail(viewer.error);
    }
    const testsupport::TempDir rawDir;
    std::string error;
    const std::vector<double> raw = measureRawTransferSecs(
        config.selfBinary, rawDir.endpoint("raw"), wireBytes, 4u << 20, config.graphRepeats, error);
    if (raw.empty())
        return fail("raw ZeroMQ baseline: " + error);

    const double nubuckSecs = median(times);
    const double rawSecs = median(raw);
    const std::string shape = std::to_string(graph.vertexCount()) + " vertices, " +
                              std::to_string(graph.faceCount()) + " faces";
    Figure t;
    t.name = names[0];
    t.description = "full graph (" + shape + "), updateMesh until trySync returns";
    t.value = nubuckSecs;
    t.unit = "s";
    t.baselineName = "raw ZeroMQ DEALER->ROUTER over ipc, same bytes in 4 MiB frames";
    t.baseline = rawSecs;
    t.baselineUnit = "s";
    t.note = "median of " + std::to_string(times.size()) + " (" + shape +
             "); of which the updateMesh call itself (encode + queue) took " +
             std::to_string(median(callTimes)) + " s";
    report.add(t);
    report.add(ratioFigure(names[1], "full graph throughput / raw ZeroMQ throughput",
                           rawSecs / nubuckSecs, t.baselineName, rawSecs, "s", GoalKind::AtLeast,
                           0.7, "raw seconds / Nubuck seconds, both medians"));
    Figure b;
    b.name = names[2];
    b.description = "bytes on the wire for the full graph";
    b.value = double(wireBytes);
    b.unit = "B";
    b.baselineName = "raw payload (3 doubles per vertex, 3 uint32 per triangle)";
    b.baseline = double(rawBytes);
    b.baselineUnit = "B";
    report.add(b);
    report.add(ratioFigure(names[3], "wire bytes / raw payload bytes",
                           double(wireBytes) / double(rawBytes), b.baselineName, double(rawBytes),
                           "B", GoalKind::AtMost, 1.15, "whole frames incl. envelope headers"));
}

struct MoveResult {
    double medianSecs = 0;
    double medianBytes = 0;
    std::size_t vertices = 0;
};

std::optional<MoveResult> oneVertexMove(const BenchConfig& config, ViewerUnderTest& viewer,
                                        std::size_t vertices, std::string& error) {
    const TorusGrid grid = TorusGrid::withVertices(vertices);
    nb::Graph graph = grid.graph();
    const nb::MeshId mesh = viewer.session.createMesh(graph);
    if (!viewer.sync()) {
        error = viewer.error;
        return std::nullopt;
    }
    std::vector<double> times;
    std::vector<double> bytes;
    const std::uint32_t count = std::uint32_t(graph.vertexCount());
    for (int k = 0; k < config.moveRepeats; ++k) {
        const std::optional<std::uint64_t> syncBytes = viewer.syncBytes();
        if (!syncBytes) {
            error = viewer.error;
            return std::nullopt;
        }
        // Spread the moved vertex over the whole id range (large ids cost more varint bytes).
        const nb::VertexId v{std::uint32_t((std::uint64_t(k) * 7919u + count - 1) % count)};
        const nb::Vec3 p = graph.position(v);
        const std::uint64_t before = viewer.session.stats().bytesSent;
        const auto start = Clock::now();
        graph.setPosition(v, nb::Vec3{p.x + 0.001, p.y, p.z});
        viewer.session.updateMesh(mesh, graph);
        if (!viewer.sync()) {
            error = viewer.error;
            return std::nullopt;
        }
        times.push_back(secondsSince(start));
        bytes.push_back(double(viewer.session.stats().bytesSent - before - *syncBytes));
    }
    viewer.session.destroy(mesh);
    viewer.sync();
    return MoveResult{median(times), median(bytes), graph.vertexCount()};
}

void vertexMoves(const BenchConfig& config, ViewerUnderTest& viewer, Report& report) {
    std::string error;
    const std::optional<MoveResult> small =
        oneVertexMove(config, viewer, config.moveSmallVertices, error);
    const std::optional<MoveResult> large =
        small ? oneVertexMove(config, viewer, config.moveLargeVertices, error) : std::nullopt;
    if (!small || !large) {
        report.notMeasured("vertex_move.latency_ratio", "one-vertex move, large / small mesh", "x",
                           GoalKind::AtMost, 1.5, error);
        report.notMeasured("vertex_move.wire_bytes", "bytes on the wire for a one-vertex move", "B",
                           GoalKind::AtMost, 64, error);
        return;
    }
    const std::string sizes =
        std::to_string(large->vertices) + " vs " + std::to_string(small->vertices) + " vertices";
    Figure t;
    t.name = "vertex_move.client_to_world";
    t.description = "one-vertex move, setPosition+updateMesh until trySync returns (" +
                    std::to_string(large->vertices) + " vertices)";
    t.value = large->medianSecs;
    t.unit = "s";
    t.baselineName = "the same at " + std::to_string(small->vertices) + " vertices";
    t.baseline = small->medianSecs;
    t.baselineUnit = "s";
    t.note = "median of " + std::to_string(config.moveRepeats) + " moves each";
    report.add(t);
    report.add(ratioFigure("vertex_move.latency_ratio", "one-vertex move latency, " + sizes,
                           large->medianSecs / small->medianSecs, t.baselineName, small->medianSecs,
                           "s", GoalKind::AtMost, 1.5, ""));
    Figure b;
    b.name = "vertex_move.wire_bytes";
    b.description =
        "bytes on the wire for one moved vertex (" + std::to_string(large->vertices) + " vertices)";
    b.value = std::max(large->medianBytes, small->medianBytes);
    b.unit = "B";
    b.goalKind = GoalKind::AtMost;
    b.goal = 64;
    b.note = "whole frame incl. envelope; " + std::to_string(small->vertices) +
             " vertices: " + std::to_string(int(small->medianBytes)) + " B, " +
             std::to_string(large->vertices) + ": " + std::to_string(int(large->medianBytes)) +
             " B";
    report.add(b);
}

// The bare side of dynamic_mesh.update_ratio, in this process's own EGL context: one
// upload of the moved positions (floats, as a renderer holds them) and one draw of the
// triangles at `viewport`, each the median over `repeats`.
struct BareUpdateSecs {
    double uploadSecs = 0;
    double drawSecs = 0;
};

std::optional<BareUpdateSecs> bareUpdate(const TorusGrid& grid, glm::ivec2 viewport, int repeats,
                                         std::string& error) {
    namespace render = nb::viewer::render;
    std::unique_ptr<render::EglHeadlessContext> context = render::EglHeadlessContext::create(error);
    if (!context)
        return std::nullopt;
    const std::vector<double> positions = grid.positions();
    const std::vector<std::uint32_t> triangles = grid.triangles();
    std::vector<glm::vec3> vertices;
    vertices.reserve(positions.size() / 3);
    float extent = 0;
    for (std::size_t k = 0; k < positions.size(); k += 3) {
        vertices.emplace_back(positions[k], positions[k + 1], positions[k + 2]);
        for (int c = 0; c < 3; ++c)
            extent = std::max(extent, std::abs(float(positions[k + c])));
    }
    std::vector<glm::uvec3> faces;
    faces.reserve(triangles.size() / 3);
    for (std::size_t k = 0; k < triangles.size(); k += 3)
        faces.emplace_back(triangles[k], triangles[k + 1], triangles[k + 2]);
    render::BareTriangleBaseline bare;
    if (!bare.initialize(vertices, faces, error))
        return std::nullopt;
    const glm::mat4 clip = glm::ortho(-extent, extent, -extent, extent, -extent, extent);
    std::vector<double> uploads, draws;
    for (int r = 0; r < repeats; ++r) {
        for (glm::vec3& v : vertices)
            v *= 1.0f + 0.001f * float(r % 2 == 0 ? 1 : -1);
        const auto start = Clock::now();
        bare.uploadPositions(vertices);
        uploads.push_back(secondsSince(start));
        const std::optional<render::FrameTiming> frame =
            bare.measureFrameTimeSecs(clip, viewport, 1, error);
        if (!frame) {
            bare.releaseGl();
            return std::nullopt;
        }
        draws.push_back(frame->minSecs);
    }
    bare.releaseGl();
    return BareUpdateSecs{median(uploads), median(draws)};
}

// A deforming surface: every vertex moves (Graph::setPositions) in each update, and the
// clock runs from the client's call until a frame of the moved mesh is drawn (a
// screenshot, which the viewer answers after applying the diff before it, uploading it
// and drawing).
void dynamicMesh(const BenchConfig& config, ViewerUnderTest& viewer, Report& report) {
    const char* name = "dynamic_mesh.update_ratio";
    const char* description = "every vertex moves: client call to frame drawn / bare transfer";
    auto fail = [&](const std::string& why) {
        report.notMeasured(name, description, "x", GoalKind::AtMost, 1.5, why);
    };
    const TorusGrid grid = TorusGrid::withTriangles(config.dynamicTriangles);
    nb::Graph graph = grid.graph();
    const std::vector<double> rest = grid.positions();
    // Faces only, as the bare draw: the frame's share is the renderer's, not its edges'.
    nb::MeshProperties facesOnly;
    facesOnly.renderMode = nb::RenderMode::Faces;
    const nb::MeshId mesh = viewer.session.createMesh(graph, facesOnly);
    nb::ScreenshotRequest shot;
    shot.width = 256;
    shot.height = 256;
    shot.returnPng = true;
    // The first frame brings up the renderer and uploads the whole mesh.
    if (const nb::Result<nb::Screenshot> warm = viewer.session.tryScreenshot(shot); !warm)
        return fail("screenshot: " + warm.error().describe());
    std::vector<double> times;
    std::uint64_t updateBytes = 0;
    std::vector<double> xyz(rest.size());
    for (int r = 0; r < config.dynamicUpdates; ++r) {
        const double scale = 1.0 + 0.01 * double(r % 5 + 1);
        for (std::size_t k = 0; k < rest.size(); ++k)
            xyz[k] = rest[k] * scale;
        const std::uint64_t before = viewer.session.stats().bytesSent;
        const auto start = Clock::now();
        graph.setPositions(xyz);
        const nb::Result<nb::UpdateStats> update = viewer.session.tryUpdateMesh(mesh, graph);
        if (!update)
            return fail("updateMesh failed: " + update.error().describe());
        const nb::Result<nb::Screenshot> frame = viewer.session.tryScreenshot(shot);
        if (!frame)
            return fail("screenshot: " + frame.error().describe());
        times.push_back(secondsSince(start));
        updateBytes = viewer.session.stats().bytesSent - before;
    }
    viewer.session.destroy(mesh);
    viewer.sync();

    std::string error;
    const testsupport::TempDir rawDir;
    const std::vector<double> raw =
        measureRawTransferSecs(config.selfBinary, rawDir.endpoint("raw"), updateBytes, 4u << 20,
                               config.dynamicUpdates, error);
    if (raw.empty())
        return fail("raw ZeroMQ baseline: " + error);
    const std::optional<BareUpdateSecs> bare = bareUpdate(
        grid, glm::ivec2(int(shot.width), int(shot.height)), config.dynamicUpdates, error);
    if (!bare)
        return fail("bare GL baseline: " + error);
    const double nubuckSecs = median(times);
    const double baseSecs = median(raw) + bare->uploadSecs + bare->drawSecs;
    const std::string shape = std::to_string(grid.vertexCount()) + " vertices, " +
                              std::to_string(grid.triangleCount()) + " triangles";
    const std::string baselineName =
        "raw ZeroMQ of the same bytes + bare GL upload + one bare draw";
    report.add(plainFigure("dynamic_mesh.client_to_frame",
                           "every vertex moved (" + shape +
                               "), setPositions + updateMesh until a 256x256 frame is returned",
                           nubuckSecs, "s", baselineName, baseSecs, "s",
                           "median of " + std::to_string(times.size()) + "; " +
                               std::to_string(updateBytes) + " B per update; baseline: raw " +
                               std::to_string(median(raw)) + " s, upload " +
                               std::to_string(bare->uploadSecs) + " s, draw " +
                               std::to_string(bare->drawSecs) + " s"));
    report.add(ratioFigure(name, description, nubuckSecs / baseSecs, baselineName, baseSecs, "s",
                           GoalKind::AtMost, 1.5,
                           "Nubuck seconds / (raw + upload + draw seconds), medians"));
}

}  // namespace

void runGraphBenchmarks(const BenchConfig& config, Report& report) {
    ViewerUnderTest viewer;
    if (!viewer.start(config)) {
        report.notMeasured("full_graph.throughput_ratio", "full graph", "x", GoalKind::AtLeast, 0.7,
                           viewer.error);
        report.notMeasured("full_graph.wire_ratio", "wire / raw payload", "x", GoalKind::AtMost,
                           1.15, viewer.error);
        report.notMeasured("vertex_move.latency_ratio", "one-vertex move", "x", GoalKind::AtMost,
                           1.5, viewer.error);
        report.notMeasured("vertex_move.wire_bytes", "one-vertex move bytes", "B", GoalKind::AtMost,
                           64, viewer.error);
        report.notMeasured("dynamic_mesh.update_ratio", "every vertex moves", "x", GoalKind::AtMost,
                           1.5, viewer.error);
        return;
    }
    fullGraph(config, viewer, report);
    vertexMoves(config, viewer, report);
    dynamicMesh(config, viewer, report);
    viewer.session.close();
    viewer.process->signal(SIGTERM);
    if (!viewer.process->wait(std::chrono::milliseconds(5000)))
        viewer.process->kill9();
}

namespace {

void measureViewerMemory(const BenchConfig& config, Report& report, bool headless) {
    const char* name =
        headless ? "viewer_memory.bytes_per_triangle" : "viewer_memory.windowed_bytes_per_triangle";
    const char* description = headless ? "viewer process VmRSS growth per triangle (--headless)"
                                       : "viewer process VmRSS growth per triangle (main window)";
    if (!headless && std::getenv("DISPLAY") == nullptr)
        return report.notMeasured(
            name, description, "B", GoalKind::AtMost, 150,
            "no display: DISPLAY is not set (./nubuck.sh bench provides one)");
    ViewerUnderTest viewer;
    if (!viewer.start(config, headless) || !viewer.sync())
        return report.notMeasured(name, description, "B", GoalKind::AtMost, 150, viewer.error);
    // A first screenshot brings up the renderer (context, programs) before the baseline.
    nb::ScreenshotRequest shot;
    shot.width = 64;
    shot.height = 64;
    shot.returnPng = true;
    const nb::Result<nb::Screenshot> warm = viewer.session.tryScreenshot(shot);
    const std::optional<std::uint64_t> before = testsupport::residentBytes(viewer.process->pid());

    const TorusGrid grid = TorusGrid::withTriangles(config.meshTriangles);
    nb::MeshId mesh;
    {
        nb::Graph graph = grid.graph();
        mesh = viewer.session.createMesh(graph);
    }
    if (!viewer.sync())
        return report.notMeasured(name, description, "B", GoalKind::AtMost, 150, viewer.error);
    // The screenshot makes the viewer upload the mesh to its (software) GPU, whose buffers
    // live in the viewer's address space too.
    const nb::Result<nb::Screenshot> upload = viewer.session.tryScreenshot(shot);
    // Resident memory once it is steady: the window may still be painting the frames the
    // mesh's arrival asked for, and the frames after the upload allocate and free
    // temporaries of their own; the figure is read after a pause and two more frames.
    std::this_thread::sleep_for(std::chrono::seconds(1));
    for (int frame = 0; frame < 2; ++frame)
        (void)viewer.session.tryScreenshot(shot);
    const std::optional<std::uint64_t> after = testsupport::residentBytes(viewer.process->pid());
    if (!before || !after)
        return report.notMeasured(name, description, "B", GoalKind::AtMost, 150,
                                  "cannot read VmRSS of the viewer");
    Figure f;
    f.name = name;
    f.description = description + std::string(" (") + std::to_string(grid.triangleCount()) +
                    " triangles, " + std::to_string(grid.vertexCount()) + " vertices)";
    f.value = (double(*after) - double(*before)) / double(grid.triangleCount());
    f.unit = "B";
    f.baselineName = "viewer VmRSS before the mesh";
    f.baseline = double(*before);
    f.baselineUnit = "B";
    f.goalKind = GoalKind::AtMost;
    f.goal = 150;
    if (warm && upload) {
        f.note = "world + renderer: a screenshot forced the GPU upload";
    } else {
        const nb::Error& e = upload ? warm.error() : upload.error();
        f.note = "world only, renderer NOT included: the viewer's screenshot failed (" +
                 e.describe() + ")";
    }
    report.add(f);
    (void)mesh;
    viewer.session.close();
    viewer.process->signal(SIGTERM);
    if (!viewer.process->wait(std::chrono::milliseconds(5000)))
        viewer.process->kill9();
}

}  // namespace

void runMemoryBenchmark(const BenchConfig& config, Report& report) {
    measureViewerMemory(config, report, true);
    measureViewerMemory(config, report, false);
}

}  // namespace nb::bench
