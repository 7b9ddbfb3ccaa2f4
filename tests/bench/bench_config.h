#pragma once
// What one run of nubuck-bench measures and with which sizes.

#include <cstddef>
#include <string>

namespace nb::bench {

struct BenchConfig {
    std::string sizeName = "full";
    // Metrics 1-2: a closed triangle mesh (torus grid) with this many vertices
    // (faces = 2 x vertices).
    std::size_t graphVertices = 1000000;
    // Metric 3: the one-vertex move at a small and a large mesh.
    std::size_t moveSmallVertices = 1000;
    std::size_t moveLargeVertices = 1000000;
    int moveRepeats = 200;
    // Metric 4.
    int eventRoundTrips = 300;
    // Metrics 5-6: triangles of the memory and frame-time mesh.
    std::size_t meshTriangles = 1000000;
    int frames = 10;
    // Repeats of the full-graph transfer (the median is reported).
    int graphRepeats = 3;
    // The deforming surface (dynamic_mesh.update_ratio): every vertex of a mesh of this
    // many triangles moves in each of these updates.
    std::size_t dynamicTriangles = 262144;
    int dynamicUpdates = 10;
    // The classroom figures: a presenter's world of this many points, these students.
    std::size_t classroomVertices = 1000000;
    std::size_t classroomStudents = 100;
    int classroomMoves = 20;
    // Browser students (classroom.web_move_latency_p99): pages, and the world's points.
    std::size_t classroomBrowsers = 20;
    std::size_t classroomWebVertices = 100000;
    // The timeline's history: checkpoints of delaunay3_demo-like insertions (about 12
    // elements each).
    std::size_t historyCheckpoints = 10000;
    // video.encode_overhead: frames of a torus of this many triangles, 1920x1080.
    std::size_t videoTriangles = 200000;
    int videoFrames = 30;
    // The CGAL adapters: faces of the torus Surface_mesh they mirror.
    std::size_t adapterFaces = 1000000;
    std::string viewerBinary;     // the real `nubuck`
    std::string relayBinary;      // `nubuck-relay`
    std::string operatorsBinary;  // `nubuck-operators` (issue 4 figures)
    std::string selfBinary;       // this program, for the helper processes
    bool verbose = false;
};

}  // namespace nb::bench
