// nubuck-robustness-client: a well-behaved libnbclient program that the fault tests start
// and kill. Connects to --endpoint, creates one mesh named --name with a grid of --side^2
// vertices, syncs, then moves vertices (one update every few milliseconds) until SIGTERM,
// and exits 0 (the session's destructor must not hang when the viewer is dead).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "nb/session.h"

namespace {
std::atomic<bool> gStop{false};
void onTerm(int) {
    gStop = true;
}
}  // namespace

int main(int argc, char** argv) {
    std::string endpoint;
    std::string name = "robustness-client";
    int side = 20;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string arg = argv[i];
        if (arg == "--endpoint")
            endpoint = argv[i + 1];
        else if (arg == "--name")
            name = argv[i + 1];
        else if (arg == "--side")
            side = std::atoi(argv[i + 1]);
    }
    if (endpoint.empty() || side < 2) {
        std::fprintf(stderr,
                     "usage: nubuck-robustness-client --endpoint E [--name N] [--side S]\n");
        return 2;
    }
    std::signal(SIGTERM, onTerm);
    nb::ConnectOptions options;
    options.endpoint = endpoint;
    options.clientName = name;
    options.connectTimeout = std::chrono::milliseconds(30000);
    options.errorHandler = [](const nb::Error&) {};
    nb::Result<nb::Session> connected = nb::Session::tryConnect(options);
    if (!connected) {
        std::fprintf(stderr, "robustness-client: %s\n", connected.error().describe().c_str());
        return 1;
    }
    nb::Session session = std::move(connected).value();
    nb::Graph graph;
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x)
            graph.addVertex(nb::Vec3{double(x), double(y), 0.0});
    for (int y = 0; y + 1 < side; ++y) {
        for (int x = 0; x + 1 < side; ++x) {
            const auto v = [&](int i, int j) { return nb::VertexId{std::uint32_t(j * side + i)}; };
            graph.addFace({v(x, y), v(x + 1, y), v(x + 1, y + 1), v(x, y + 1)});
        }
    }
    nb::MeshProperties properties;
    properties.name = name;
    const nb::MeshId mesh = session.createMesh(graph, properties);
    (void)session.trySync();
    std::uint32_t k = 0;
    while (!gStop) {
        const nb::VertexId v{k % std::uint32_t(side * side)};
        const nb::Vec3 p = graph.position(v);
        graph.setPosition(v, nb::Vec3{p.x, p.y, p.z + 0.01});
        session.updateMesh(mesh, graph);
        session.processEvents(std::chrono::milliseconds(0));
        ++k;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return 0;
}
