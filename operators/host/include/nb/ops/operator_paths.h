#pragma once

#include <cstddef>
#include <string>

#include "nb/graph.h"
#include "nb/ops/algorithms.h"
#include "nb/ops/graph_conversion.h"
#include "nb/ops/platonic_solids.h"
#include "nb/ops/random_points.h"

// What each built-in operator computes, from its input to the nb::Graph it sends: the
// operators call exactly these, and benchmarks and tests call them to time or check the
// operator path without a viewer.
namespace nb::ops {

/// An operator's result: the graph to show, a note for the log (adjusted parameters,
/// degenerate input; empty if none) and a one-line summary for its panel.
struct OperatorOutput {
    Graph graph;
    std::string message;
    std::string summary;
};

/// A note for the log and a summary, as in OperatorOutput, for an operator that keeps its
/// graph between runs.
struct OperatorNotes {
    std::string message;
    std::string summary;
};

/// Random Points draws into the graph it keeps between panel changes, so a new count
/// sends only the added or removed points, a new seed only moves (see PointGraph).
OperatorNotes randomPointsInto(const RandomPointsParams& params, PointGraph& points);
/// `scale` is exact rational text; an invalid one gives an empty graph and a message.
OperatorOutput platonicSolidOutput(PlatonicSolid solid, const std::string& scale);
OperatorOutput convexHullOutput(const PointSet& points, Kernel kernel);
OperatorOutput delaunayOutput(const PointSet& points, Kernel kernel);
OperatorOutput voronoiOutput(const PointSet& points, Kernel kernel, double marginFraction);
/// The tetrahedra of a 3-D Delaunay triangulation of `points` as separate closed
/// tetrahedra (four own vertices, four triangles each, one colour per tetrahedron), each
/// moved away from the centre of the points by `explode` times its centroid's offset from
/// it: 0 shows the triangulation whole, with the input's exact coordinates.
PolyMesh explodedTetrahedra(const PointSet& points, const TetrahedralizationResult& cells,
                            double explode);

/// Benchmark seams. The bare CGAL hull (CGAL::convex_hull_3 of the doubles into a
/// Surface_mesh, exact kernel) returning its vertex count ...
std::size_t bareCgalHull(const PointSet& points);
/// ... against the operator path: graph -> exact world points -> exact hull with merged
/// faces -> graph (everything the Convex Hull operator does except the socket).
Graph hullOperatorPath(const Graph& input);
/// The Random Points operator's path into a new graph: generation with exact coordinates
/// -> graph.
Graph randomPointsOperatorPath(std::int64_t count, std::uint64_t seed,
                               PointDomain domain = PointDomain::Ball);

}  // namespace nb::ops
