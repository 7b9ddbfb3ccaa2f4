// The speed targets of libnbclient, measured (a benchmark, not a timed test):
//  - wire size of a 1,000,000-vertex / 2,000,000-face graph vs. its raw payload
//    (three doubles per vertex, three 32-bit indices per face), target <= 1.15;
//  - bytes on the wire for moving one vertex of it, target <= 64;
//  - cost of one update after moving a vertex, at 1,000 and at 1,000,000 vertices,
//    through nb::testing::MeshUpdateEncoder (the session's encode path) and through a
//    real nb::Session (no viewer attached: the I/O thread discards graph frames, which a
//    reconnect would re-send anyway), target ratio <= 1.5.
//     nbclient_graph_bench [rings segments]   (default 1000 1000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "nb/session.h"
#include "nb/testing.h"
#include "test_meshes.h"

namespace {

using Clock = std::chrono::steady_clock;

double medianMicros(std::vector<double> samples) {
    std::sort(samples.begin(), samples.end());
    return samples[samples.size() / 2];
}

// Median microseconds of `iterations` single-vertex updates, after a warm-up.
template <class Update>
double updateMicros(nb::Graph& g, int iterations, Update update) {
    std::mt19937 random(7);
    std::uniform_int_distribution<std::uint32_t> pick(
        0, static_cast<std::uint32_t>(g.vertexCount() - 1));
    std::vector<double> samples;
    for (int i = 0; i < iterations + 100; ++i) {
        nb::VertexId v{pick(random)};
        auto start = Clock::now();
        g.setPosition(v, nb::Vec3{0.5 * i, 1.0, -2.0});
        update();
        double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
        if (i >= 100)
            samples.push_back(us);
    }
    return medianMicros(samples);
}

}  // namespace

int main(int argc, char** argv) {
    std::uint32_t rings = argc > 2 ? std::atoi(argv[1]) : 1000;
    std::uint32_t segments = argc > 2 ? std::atoi(argv[2]) : 1000;

    auto buildStart = Clock::now();
    nb::Graph big = nb::test::makeTorus(rings, segments);
    double buildSecs = std::chrono::duration<double>(Clock::now() - buildStart).count();
    nb::testing::MeshUpdateEncoder bigEncoder(nb::MeshId{1}, 1);
    auto encodeStart = Clock::now();
    std::size_t wire = bigEncoder.updateBytes(big).value();
    double encodeSecs = std::chrono::duration<double>(Clock::now() - encodeStart).count();
    std::size_t raw = nb::testing::rawPayloadBytes(big);
    big.setPosition(nb::VertexId{static_cast<std::uint32_t>(big.vertexCount() - 1)},
                    nb::Vec3{1, 2, 3});
    std::size_t moveBytes = bigEncoder.updateBytes(big).value();

    nb::Graph small = nb::test::makeTorus(25, 40);  // 1,000 vertices
    nb::testing::MeshUpdateEncoder smallEncoder(nb::MeshId{1}, 1);
    (void)smallEncoder.update(small);
    double smallUs = updateMicros(small, 3000, [&] { (void)smallEncoder.update(small); });
    double bigUs = updateMicros(big, 3000, [&] { (void)bigEncoder.update(big); });

    nb::ConnectOptions options;
    options.endpoint = "ipc:///tmp/nbclient-bench-no-viewer";
    options.waitForViewer = false;
    auto session = nb::Session::tryConnect(options).value();
    nb::MeshId smallMesh = session.createMesh(small);
    nb::MeshId bigMesh = session.createMesh(big);
    double smallSessionUs =
        updateMicros(small, 3000, [&] { session.updateMesh(smallMesh, small); });
    double bigSessionUs = updateMicros(big, 3000, [&] { session.updateMesh(bigMesh, big); });

    std::printf("graph: %zu vertices, %zu faces (built in %.2f s, full encode %.2f s)\n",
                big.vertexCount(), big.faceCount(), buildSecs, encodeSecs);
    std::printf("wire bytes %zu / raw payload %zu = %.3f (target <= 1.15)\n", wire, raw,
                double(wire) / double(raw));
    std::printf("one-vertex move: %zu bytes on the wire (target <= 64)\n", moveBytes);
    std::printf(
        "update after one move, encoder: %.2f us at %zu vertices, %.2f us at %zu: ratio %.2f\n",
        smallUs, small.vertexCount(), bigUs, big.vertexCount(), bigUs / smallUs);
    std::printf(
        "update after one move, session: %.2f us at %zu vertices, %.2f us at %zu: ratio %.2f"
        " (target <= 1.5)\n",
        smallSessionUs, small.vertexCount(), bigSessionUs, big.vertexCount(),
        bigSessionUs / smallSessionUs);
    return 0;
}
