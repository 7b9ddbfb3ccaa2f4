#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "nb/ops/poly_mesh.h"

// The CGAL-backed algorithms of the built-in operators. Each is written once against a
// CGAL kernel and compiled twice: with Epeck (exact predicates and constructions, exact
// rational input and output) and with Epick (exact predicates, double constructions).
// This header includes no CGAL; the instantiations live in two translation units.
namespace nb::ops {

enum class Kernel {
    Exact,    // CGAL::Epeck: input from exact text when present, output exact
    Inexact,  // CGAL::Epick: input from the doubles; new points have no exact value
};

// The convex hull of a point set, in the dimension the points span.
struct HullResult {
    // 3-D: a closed convex polyhedron whose faces are maximal (coplanar triangles merged
    // into one convex polygon, counter-clockwise seen from outside) and whose vertices are
    // the extreme input points. 2-D: one convex polygon face. 1-D: two vertices and one
    // edge. 0-D: one vertex. No points: empty. Vertices keep the input's exact text.
    PolyMesh mesh;
    int dimension = -1;                     // affine dimension of the input: -1 (empty) ... 3
    std::string message;                    // non-empty for lower-dimensional input or duplicates
    std::vector<std::uint32_t> inputIndex;  // per hull vertex: the input point it is
};

HullResult convexHull(const PointSet& points, Kernel kernel);

// The 2-D Delaunay triangulation of the points projected to the xy-plane (z = 0 in the
// output). Points with equal (x, y) are merged (the first one is kept). Faces are the
// finite triangles, counter-clockwise seen from +z; collinear input gives a path of edges.
struct TriangulationResult {
    PolyMesh mesh;
    int dimension = -1;  // of the triangulation: -1 (empty), 0, 1 or 2
    std::string message;
    std::vector<std::uint32_t> inputIndex;  // per output vertex: the input point it is
};

TriangulationResult delaunay2(const PointSet& points, Kernel kernel);

// The Voronoi diagram of the points projected to the xy-plane, clipped to their bounding
// box enlarged by `marginFraction` of its larger side (at least 1 unit when the box is
// flat). One face per site (counter-clockwise seen from +z), coloured per cell; cells
// share their vertices. With the exact kernel every vertex is exact (circumcentres and
// box intersections are rational). Fewer than one distinct site gives an empty mesh.
struct VoronoiResult {
    PolyMesh mesh;
    std::string message;
    std::vector<std::uint32_t> siteOfFace;  // per face: the input index of its site
};

VoronoiResult voronoi2(const PointSet& points, Kernel kernel, double marginFraction = 0.25);

// The 3-D Delaunay triangulation of the points: its finite tetrahedra, each as four input
// indices in positive orientation (the fourth on the positive side of the first three,
// counter-clockwise seen from outside). Equal points are merged (one of them is kept).
// Coplanar, collinear or fewer than four distinct points have no tetrahedra: `dimension`
// says what they span and `message` says why nothing is there.
struct TetrahedralizationResult {
    std::vector<std::array<std::uint32_t, 4>> cells;
    int dimension = -1;  // of the triangulation: -1 (empty) ... 3
    std::string message;
};

TetrahedralizationResult delaunay3(const PointSet& points, Kernel kernel);

// Benchmark seams: the bare CGAL hull (CGAL::convex_hull_3 into a Surface_mesh, nothing
// else) of the doubles, returning the number of hull vertices so the work is not elided;
// compare with convexHull(), which adds exact input, face merging and conversion.
std::size_t bareCgalHullVertexCount(const PointSet& points, Kernel kernel);
// ... and the bare CGAL generator (CGAL::Random_points_in_cube_3 of radius 1 into a
// vector of Epick points), returning the sum of the x coordinates so the work is not
// elided; compare with randomPoints(), which adds exact coordinates.
double bareCgalRandomPointsInCube(std::size_t count, std::uint64_t seed);

}  // namespace nb::ops
