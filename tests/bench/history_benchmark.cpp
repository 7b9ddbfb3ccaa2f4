#include "history_benchmark.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "viewer/core/history.h"
#include "viewer/world/world.h"

namespace nb::bench {

namespace {

using Clock = std::chrono::steady_clock;

constexpr viewer::ClientInstance kClient{0xde1a};
const viewer::MeshKey kMesh{kClient, 1};

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::size_t heapBytes() {
    return mallinfo2().uordblks;
}

// One insertion step: four new vertices around a point of a spiral, the four triangles
// of their tetrahedron, and two triangles of the step before removed (the flips an
// insertion makes). So the world grows by about 12 elements per step.
struct Insertion {
    std::vector<double> xyz;
    std::vector<std::uint32_t> cycles;
    std::vector<std::uint32_t> removed;
    viewer::GraphDiffView view(std::uint32_t step) const {
        viewer::GraphDiffView diff;
        diff.addedVertices.firstId = 4 * step;
        diff.addedVertices.positions = xyz;
        diff.addedFaces.firstId = 4 * step;
        diff.addedFaces.uniformSize = 3;
        diff.addedFaces.vertexIds = cycles;
        diff.addedFaces.firstImplicitEdgeId = 6 * step;
        diff.removedFaces = removed;
        return diff;
    }
};

Insertion insertion(std::uint32_t step) {
    Insertion in;
    const double t = step * 0.01;
    const double c[3] = {std::cos(t) * (1 + t), std::sin(t) * (1 + t), t * 0.1};
    const double d[4][3] = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
    for (const auto& o : d)
        in.xyz.insert(in.xyz.end(), {c[0] + o[0], c[1] + o[1], c[2] + o[2]});
    const std::uint32_t v = 4 * step;
    in.cycles = {v, v + 2, v + 1, v, v + 1, v + 3, v + 1, v + 2, v + 3, v, v + 3, v + 2};
    if (step > 0)
        in.removed = {4 * (step - 1), 4 * (step - 1) + 1};
    return in;
}

}  // namespace

void runHistoryBenchmarks(const BenchConfig& config, Report& report) {
    const std::uint32_t steps = std::uint32_t(config.historyCheckpoints);
    const std::string size = std::to_string(steps) + " checkpoints";

    // The baseline: the same insertions applied to a world without a history, each timed.
    std::vector<double> stepSeconds(steps + 1, 0.0);
    std::size_t plainHeap = 0;
    {
        const std::size_t before = heapBytes();
        viewer::World plain;
        plain.clientConnected(kClient, "delaunay");
        (void)plain.createMesh(kMesh, {});
        for (std::uint32_t s = 0; s < steps; ++s) {
            const Insertion in = insertion(s);
            const auto start = Clock::now();
            (void)plain.applyGraphDiff(kMesh, in.view(s));
            stepSeconds[s + 1] = secondsSince(start);
        }
        plainHeap = heapBytes() - before;
    }

    const std::size_t before = heapBytes();
    viewer::World world;
    viewer::History history(world);
    world.clientConnected(kClient, "delaunay");
    (void)world.createMesh(kMesh, {});
    for (std::uint32_t s = 0; s < steps; ++s) {
        const Insertion in = insertion(s);
        if (viewer::CommandResult e = world.applyGraphDiff(kMesh, in.view(s))) {
            return report.notMeasured("history.seek_ratio", size, "x", GoalKind::AtMost, 2,
                                      "the insertion did not apply: " + e->message);
        }
        viewer::StepCheckpointInfo checkpoint;
        checkpoint.session = viewer::SessionId{1};
        checkpoint.checkpoint = s + 1;
        checkpoint.phase = "insert";
        history.checkpoint(checkpoint, "delaunay");
    }
    const std::size_t historyHeap = heapBytes() - before;
    const std::size_t elements = world.mesh(kMesh)->graph().vertexCount() +
                                 world.mesh(kMesh)->graph().edgeCount() +
                                 world.mesh(kMesh)->graph().faceCount();
    const std::size_t last = history.lastPosition();

    // Seeks backwards by k from the newest step, against applying those k steps forward.
    std::string notes;
    double worst = 0.0;
    for (std::size_t k : {std::size_t(10), std::size_t(100), std::size_t(1000)}) {
        if (k * 2 > last)
            continue;
        double best = 1e30;
        for (int repeat = 0; repeat < 3; ++repeat) {
            history.show(last);
            const auto start = Clock::now();
            history.show(last - k);
            best = std::min(best, secondsSince(start));
        }
        double forward = 0.0;
        for (std::size_t p = last - k + 1; p <= last; ++p)
            forward += stepSeconds[p];
        const double ratio = best / forward;
        worst = std::max(worst, ratio);
        notes += "k=" + std::to_string(k) + ": " + std::to_string(best * 1e3).substr(0, 6) +
                 " ms vs " + std::to_string(forward * 1e3).substr(0, 6) + " ms (" +
                 std::to_string(ratio).substr(0, 5) + "x); ";
    }
    std::vector<double> backs;
    for (std::size_t p = last; p > last - std::min<std::size_t>(last, 20); --p) {
        history.show(p);
        const auto start = Clock::now();
        history.show(p - 1);
        backs.push_back(secondsSince(start));
    }
    std::sort(backs.begin(), backs.end());
    const double stepBack = backs.empty() ? 0.0 : backs[backs.size() / 2];
    history.showLive();
    const viewer::HistoryStats stats = history.stats();
    const std::string world_ =
        std::to_string(elements) + " elements, " + std::to_string(stats.keyframes) + " keyframes";

    report.add(Figure{
        .name = "history.seek_ratio",
        .description = "seek back k steps (worst of k = 10, 100, 1000), " + size + ", " + world_,
        .value = worst,
        .unit = "x",
        .goalKind = GoalKind::AtMost,
        .goal = 2,
        .note = notes + "seek: History::show from the newest step, best of 3; forward: the same "
                        "steps' diffs applied to a world without history"});
    report.add(Figure{.name = "history.step_back_ms",
                      .description = "one step back (median of 20), " + size,
                      .value = stepBack * 1e3,
                      .unit = "ms",
                      .goalKind = GoalKind::AtMost,
                      .goal = 1000.0 / 60,
                      .note = "History::show(p - 1) from p; a frame at 60 Hz is 16.7 ms"});
    const double held = double(historyHeap > plainHeap ? historyHeap - plainHeap : 0);
    report.add(
        Figure{.name = "history.memory_ratio",
               .description = "history heap / encoded changes, " + size,
               .value = held / double(std::max<std::size_t>(stats.receivedBytes, 1)),
               .unit = "x",
               .baselineName = "encoded changes received",
               .baseline = double(stats.receivedBytes),
               .baselineUnit = "B",
               .goalKind = GoalKind::AtMost,
               .goal = 2,
               .note = "heap growth (mallinfo2) of world + history minus that of the world alone; "
                       "counted by the history: " +
                       std::to_string(stats.changeBytes) + " B of changes, " +
                       std::to_string(stats.inverseBytes) + " B of their inverses, " +
                       std::to_string(stats.keyframeBytes) + " B in " +
                       std::to_string(stats.keyframes) + " keyframes"});
}

}  // namespace nb::bench
