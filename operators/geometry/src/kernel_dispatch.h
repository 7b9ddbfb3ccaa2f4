#pragma once

#include "nb/ops/algorithms.h"

// The per-kernel entry points behind nb/ops/algorithms.h's dispatchers.
namespace nb::ops::detail {

HullResult convexHullExact(const PointSet& ps);
TriangulationResult delaunay2Exact(const PointSet& ps);
TetrahedralizationResult delaunay3Exact(const PointSet& ps);
VoronoiResult voronoi2Exact(const PointSet& ps, double margin);
std::size_t bareHullExact(const PointSet& ps);

HullResult convexHullInexact(const PointSet& ps);
TriangulationResult delaunay2Inexact(const PointSet& ps);
TetrahedralizationResult delaunay3Inexact(const PointSet& ps);
VoronoiResult voronoi2Inexact(const PointSet& ps, double margin);
std::size_t bareHullInexact(const PointSet& ps);

}  // namespace nb::ops::detail
