#include "nb/ops/operator_paths.h"

#include "nb/ops/graph_conversion.h"

#include <cmath>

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

PolyMesh explodedTetrahedra(const PointSet& points, const TetrahedralizationResult& cells,
                            double explode) {
    PolyMesh mesh;
    if (cells.cells.empty()) {
        return mesh;
    }
    Vec3 centre;
    for (const Vec3& p : points.positions) {
        centre = {centre.x + p.x, centre.y + p.y, centre.z + p.z};
    }
    const double n = double(points.size());
    centre = {centre.x / n, centre.y / n, centre.z / n};
    const bool exact = explode == 0.0 && !points.exact.empty();
    mesh.positions.reserve(4 * cells.cells.size());
    for (std::size_t t = 0; t < cells.cells.size(); ++t) {
        const auto& cell = cells.cells[t];
        Vec3 c;
        for (std::uint32_t i : cell) {
            const Vec3& p = points.positions[i];
            c = {c.x + p.x / 4, c.y + p.y / 4, c.z + p.z / 4};
        }
        const Vec3 shift{(c.x - centre.x) * explode, (c.y - centre.y) * explode,
                         (c.z - centre.z) * explode};
        const std::uint32_t first = std::uint32_t(mesh.positions.size());
        for (std::uint32_t i : cell) {
            const Vec3& p = points.positions[i];
            mesh.addVertex({p.x + shift.x, p.y + shift.y, p.z + shift.z},
                           exact ? std::optional(points.exact[i]) : std::nullopt);
        }
        // (a, b, c, d) is positively oriented: each face turns away from the fourth vertex.
        const std::uint32_t a = first, b = first + 1, cc = first + 2, d = first + 3;
        for (const std::vector<std::uint32_t>& face :
             {std::vector{a, cc, b}, std::vector{a, b, d}, std::vector{b, cc, d},
              std::vector{a, d, cc}}) {
            mesh.faces.push_back(face);
        }
        // Hues a golden angle apart, so neighbours differ.
        const double hue = std::fmod(double(t) * 0.618033988749895, 1.0) * 6.0;
        const double x = 1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0);
        const double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
        const double* pick = rgb[int(hue) % 6];
        auto channel = [](double v) { return Rgba(std::lround(80 + 160 * v)); };
        const Rgba colour =
            (channel(pick[0]) << 24) | (channel(pick[1]) << 16) | (channel(pick[2]) << 8) | 0xFFu;
        mesh.faceColors.insert(mesh.faceColors.end(), 4, colour);
    }
    return mesh;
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
