// hello_mesh: the smallest Nubuck client. It connects to the viewer (the one named by
// NUBUCK_VIEWER, or the default loopback endpoint; with --spawn it starts one), shows a
// tetrahedron and writes one line to the viewer's log.
#include <cstdio>
#include <cstring>

#include "nb/nb.h"

int main(int argc, char** argv) {
    nb::ConnectOptions options;
    options.clientName = "hello_mesh";
    options.spawnViewer = argc > 1 && std::strcmp(argv[1], "--spawn") == 0;

    nb::Result<nb::Session> connected = nb::Session::tryConnect(options);
    if (!connected) {
        std::fprintf(stderr, "hello_mesh: %s\n", connected.error().message.c_str());
        return 1;
    }
    nb::Session session = std::move(connected).value();

    nb::Graph graph;
    const nb::VertexId a = graph.addVertex(nb::Vec3{1, 1, 1});
    const nb::VertexId b = graph.addVertex(nb::Vec3{1, -1, -1});
    const nb::VertexId c = graph.addVertex(nb::Vec3{-1, 1, -1});
    const nb::VertexId d = graph.addVertex(nb::Vec3{-1, -1, 1});
    // Counter-clockwise seen from outside.
    graph.addFace({a, b, c});
    graph.addFace({a, d, b});
    graph.addFace({a, c, d});
    graph.addFace({b, d, c});

    nb::MeshProperties properties;
    properties.name = "Tetrahedron";
    properties.renderMode = nb::RenderMode::All;
    session.createMesh(graph, properties);
    session.log("hello from hello_mesh: a tetrahedron with 4 faces");

    // Wait until the viewer has applied everything, so the mesh is there when we exit.
    if (nb::Result<void> synced = session.trySync(); !synced) {
        std::fprintf(stderr, "hello_mesh: %s\n", synced.error().message.c_str());
        return 1;
    }
    std::printf("hello_mesh: sent a tetrahedron to %s\n", session.endpoint().c_str());
    return 0;
}
