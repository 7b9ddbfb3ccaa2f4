// A client process for the exit-time test. It connects (or not) to <endpoint>, waits for
// "go" on stdin, then queues a lot of work for a viewer that is dead by now, prints
// "exiting" and returns from main. The parent measures how long the exit takes.
//     nbclient_dead_peer_child <endpoint> wait|nowait
#include <cstdio>
#include <iostream>
#include <string>

#include "nb/session.h"

int main(int argc, char** argv) {
    if (argc != 3)
        return 2;
    nb::ConnectOptions options;
    options.endpoint = argv[1];
    options.clientName = "dead-peer-child";
    options.waitForViewer = std::string(argv[2]) == "wait";
    options.connectTimeout = std::chrono::milliseconds(10000);
    options.errorHandler = [](const nb::Error&) {};
    auto session = nb::Session::tryConnect(options);
    if (!session) {
        std::printf("connect failed: %s\n", session.error().describe().c_str());
        return 3;
    }
    std::printf("connected\n");
    std::fflush(stdout);
    std::string line;
    std::getline(std::cin, line);
    nb::Graph graph;
    for (int i = 0; i < 1000; ++i)
        graph.addVertex(nb::Vec3{double(i), 0, 0});
    nb::MeshId mesh = session.value().createMesh();
    for (int i = 0; i < 3000; ++i) {
        graph.setPosition(nb::VertexId{static_cast<std::uint32_t>(i % 1000)},
                          nb::Vec3{0, double(i), 0});
        session.value().updateMesh(mesh, graph);
        session.value().logf("step %d of 3000 (100%%)", i);
    }
    std::printf("exiting\n");
    std::fflush(stdout);
    return 0;
}
