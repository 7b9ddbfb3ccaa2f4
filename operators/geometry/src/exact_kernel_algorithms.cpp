// The exact-kernel (CGAL::Epeck) instantiation of the geometry algorithms.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "cgal_algorithms_impl.h"
#include "kernel_dispatch.h"

namespace nb::ops::detail {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

HullResult convexHullExact(const PointSet& ps) {
    return cgal_impl::convexHull<Epeck>(ps);
}
TetrahedralizationResult delaunay3Exact(const PointSet& ps) {
    return cgal_impl::delaunay3<Epeck>(ps);
}
TriangulationResult delaunay2Exact(const PointSet& ps) {
    return cgal_impl::delaunay2<Epeck>(ps);
}
VoronoiResult voronoi2Exact(const PointSet& ps, double margin) {
    return cgal_impl::voronoi2<Epeck>(ps, margin);
}
std::size_t bareHullExact(const PointSet& ps) {
    return cgal_impl::bareHullVertexCount<Epeck>(ps);
}

}  // namespace nb::ops::detail
