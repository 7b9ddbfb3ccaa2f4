#include "adapter_benchmark.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "nb/cgal/surface_mesh.h"
#include "torus_mesh.h"

namespace nb::bench {

namespace {

using Clock = std::chrono::steady_clock;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// The torus as a Surface_mesh of kernel K (coordinates from the same doubles).
template <class K>
CGAL::Surface_mesh<typename K::Point_3> torusMesh(const TorusGrid& grid) {
    using Mesh = CGAL::Surface_mesh<typename K::Point_3>;
    Mesh mesh;
    const std::vector<double> xyz = grid.positions();
    const std::vector<std::uint32_t> triangles = grid.triangles();
    mesh.reserve(typename Mesh::size_type(grid.vertexCount()),
                 typename Mesh::size_type(3 * grid.triangleCount() / 2),
                 typename Mesh::size_type(grid.triangleCount()));
    std::vector<typename Mesh::Vertex_index> vertices;
    vertices.reserve(grid.vertexCount());
    for (std::size_t i = 0; i < xyz.size(); i += 3)
        vertices.push_back(mesh.add_vertex(typename K::Point_3(xyz[i], xyz[i + 1], xyz[i + 2])));
    for (std::size_t i = 0; i < triangles.size(); i += 3)
        mesh.add_face(vertices[triangles[i]], vertices[triangles[i + 1]],
                      vertices[triangles[i + 2]]);
    return mesh;
}

// The baseline: the mesh's points and its faces' vertex indices copied into vectors, as a
// hand-written export would.
template <class Mesh>
double bareCopySeconds(const Mesh& mesh, std::size_t& checksum) {
    const auto start = Clock::now();
    std::vector<double> xyz;
    xyz.reserve(3 * mesh.number_of_vertices());
    for (auto v : mesh.vertices()) {
        const auto& p = mesh.point(v);
        xyz.push_back(CGAL::to_double(p.x()));
        xyz.push_back(CGAL::to_double(p.y()));
        xyz.push_back(CGAL::to_double(p.z()));
    }
    std::vector<std::uint32_t> cycles;
    cycles.reserve(3 * mesh.number_of_faces());
    for (auto f : mesh.faces()) {
        for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            cycles.push_back(std::uint32_t(v.idx()));
    }
    const double seconds = secondsSince(start);
    checksum += xyz.size() + cycles.size();
    return seconds;
}

// The floor of any adapter: a fresh nb::Graph filled from the bare copy's arrays (vertices
// and faces added in order, no matching against an earlier state).
double graphFillSeconds(const TorusGrid& grid) {
    const std::vector<double> xyz = grid.positions();
    const std::vector<std::uint32_t> triangles = grid.triangles();
    const auto start = Clock::now();
    Graph graph;
    std::vector<VertexId> ids;
    ids.reserve(grid.vertexCount());
    for (std::size_t i = 0; i < xyz.size(); i += 3)
        ids.push_back(graph.addVertex(Vec3{xyz[i], xyz[i + 1], xyz[i + 2]}));
    for (std::size_t i = 0; i < triangles.size(); i += 3)
        graph.addFace({ids[triangles[i]], ids[triangles[i + 1]], ids[triangles[i + 2]]});
    return secondsSince(start);
}

template <class Point>
double firstUpdateSeconds(const CGAL::Surface_mesh<Point>& mesh, bool& complete,
                          std::size_t& faces) {
    cgal::SurfaceMeshAdapter<Point> adapter;
    const auto start = Clock::now();
    complete = adapter.update(mesh).complete();
    const double seconds = secondsSince(start);
    faces = adapter.graph().faceCount();
    return seconds;
}

std::string millis(double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f ms", seconds * 1e3);
    return text;
}

}  // namespace

void runAdapterBenchmarks(const BenchConfig& config, Report& report) {
    const TorusGrid grid = TorusGrid::withTriangles(config.adapterFaces);
    const std::string size = std::to_string(grid.triangleCount()) + " faces";
    const auto inexact = torusMesh<Epick>(grid);

    // Best of a few runs each: the machine is shared.
    const int repeats = config.adapterFaces >= 500000 ? 2 : 3;
    std::size_t checksum = 0;
    double bare = 1e300, adapted = 1e300, exact = 1e300;
    bool complete = true;
    std::size_t faces = 0;
    for (int r = 0; r < repeats; ++r) {
        bare = std::min(bare, bareCopySeconds(inexact, checksum));
        bool ok = false;
        adapted = std::min(adapted, firstUpdateSeconds(inexact, ok, faces));
        complete = complete && ok && faces == grid.triangleCount();
    }
    {
        const auto exactMesh = torusMesh<Epeck>(grid);
        for (int r = 0; r < repeats; ++r) {
            bool ok = false;
            std::size_t exactFaces = 0;
            exact = std::min(exact, firstUpdateSeconds(exactMesh, ok, exactFaces));
            complete = complete && ok && exactFaces == grid.triangleCount();
        }
    }
    const std::string check = complete ? "" : "; the adapter skipped elements (not a fair run)";
    double fill = 1e300;
    for (int r = 0; r < repeats; ++r)
        fill = std::min(fill, graphFillSeconds(grid));

    report.add(Figure{
        .name = "adapters.surface_mesh_ratio",
        .description = "SurfaceMeshAdapter<Epick> first update, " + size,
        .value = adapted / bare,
        .unit = "x",
        .baselineName = "bare copy of points and face indices",
        .baseline = bare * 1e3,
        .baselineUnit = "ms",
        .goalKind = GoalKind::AtMost,
        .goal = 3,
        .note = "adapter " + millis(adapted) + ", best of " + std::to_string(repeats) +
                "; filling a fresh nb::Graph from the bare arrays alone takes " + millis(fill) +
                " (" + std::to_string(int(fill / bare + 0.5)) + "x the bare copy)" + check});
    report.add(Figure{.name = "adapters.exact_ratio",
                      .description = "SurfaceMeshAdapter<Epeck> first update (exact coordinates "
                                     "as rational text), " +
                                     size,
                      .value = exact / adapted,
                      .unit = "x",
                      .baselineName = "the Epick adapter on the same mesh",
                      .baseline = adapted * 1e3,
                      .baselineUnit = "ms",
                      .goalKind = GoalKind::AtMost,
                      .goal = 3,
                      .note = "Epeck adapter " + millis(exact) + check});

    // 1% of the vertices move (every hundredth, along z), then one update.
    auto moved = inexact;
    cgal::SurfaceMeshAdapter<Epick::Point_3> adapter;
    adapter.update(moved);
    std::size_t count = 0;
    for (auto v : moved.vertices()) {
        if (v.idx() % 100 == 0) {
            const auto& p = moved.point(v);
            moved.point(v) = Epick::Point_3(p.x(), p.y(), p.z() + 0.01);
            ++count;
        }
    }
    const auto start = Clock::now();
    const bool incrementalComplete = adapter.update(moved).complete();
    const double incremental = secondsSince(start);
    report.add(Figure{.name = "adapters.incremental",
                      .description = "update after moving 1% of the vertices (" +
                                     std::to_string(count) + "), " + size,
                      .value = incremental / (0.01 * adapted),
                      .unit = "x",
                      .baselineName = "1% of the first update",
                      .baseline = 0.01 * adapted * 1e3,
                      .baselineUnit = "ms",
                      .goalKind = GoalKind::AtMost,
                      .goal = 2,
                      .note = "update " + millis(incremental) +
                              (incrementalComplete ? "" : "; the adapter skipped elements")});
    (void)checksum;
}

}  // namespace nb::bench
