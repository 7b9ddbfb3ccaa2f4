#include "nb/ops/operator_paths.h"

#include "nb/ops/graph_conversion.h"

namespace nb::ops {
namespace {

std::string counts(const PolyMesh& mesh) {
    return std::to_string(mesh.vertexCount()) + " vertices, " + std::to_string(mesh.edgeCount()) +
           " edges, " + std::to_string(mesh.faces.size()) + " faces";
}

}  // namespace

OperatorNotes randomPointsInto(const RandomPointsParams& params, PointGraph& points) {
    auto result = randomPoints(params);
    points.assign(result.mesh);
    return {std::move(result.message), std::to_string(result.mesh.vertexCount()) + " points"};
}

OperatorOutput platonicSolidOutput(PlatonicSolid solid, const std::string& scale) {
    const auto mesh = platonicSolid(solid, scale);
    if (!mesh) {
        return {Graph(), "scale '" + scale + "' is not a positive rational number", "no solid"};
    }
    return {toGraph(*mesh), {}, counts(*mesh)};
}

OperatorOutput convexHullOutput(const PointSet& points, Kernel kernel) {
    auto hull = convexHull(points, kernel);
    OperatorOutput out{toGraph(hull.mesh), std::move(hull.message), {}};
    out.summary = counts(hull.mesh) + " (dimension " + std::to_string(hull.dimension) + ")";
    return out;
}

OperatorOutput delaunayOutput(const PointSet& points, Kernel kernel) {
    auto dt = delaunay2(points, kernel);
    OperatorOutput out{toGraph(dt.mesh), std::move(dt.message), {}};
    out.summary = counts(dt.mesh);
    return out;
}

OperatorOutput voronoiOutput(const PointSet& points, Kernel kernel, double marginFraction) {
    auto vd = voronoi2(points, kernel, marginFraction);
    OperatorOutput out{toGraph(vd.mesh), std::move(vd.message), {}};
    out.summary = std::to_string(vd.mesh.faces.size()) + " cells, " +
                  std::to_string(vd.mesh.vertexCount()) + " vertices";
    return out;
}

std::size_t bareCgalHull(const PointSet& points) {
    return bareCgalHullVertexCount(points, Kernel::Exact);
}

Graph hullOperatorPath(const Graph& input) {
    InputMesh mesh;
    mesh.graph = &input;
    return convexHullOutput(worldPoints({mesh}), Kernel::Exact).graph;
}

Graph randomPointsOperatorPath(std::int64_t count, std::uint64_t seed, PointDomain domain) {
    PointGraph points;
    randomPointsInto({domain, count, 1.0, seed}, points);
    return points.graph();
}

}  // namespace nb::ops
