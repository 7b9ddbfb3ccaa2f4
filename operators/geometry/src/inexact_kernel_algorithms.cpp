// The inexact-kernel (CGAL::Epick) instantiation of the geometry algorithms.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/point_generators_3.h>

#include <algorithm>
#include <iterator>
#include <vector>

#include "cgal_algorithms_impl.h"
#include "kernel_dispatch.h"

namespace nb::ops::detail {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

HullResult convexHullInexact(const PointSet& ps) {
    return cgal_impl::convexHull<Epick>(ps);
}
TetrahedralizationResult delaunay3Inexact(const PointSet& ps) {
    return cgal_impl::delaunay3<Epick>(ps);
}
TriangulationResult delaunay2Inexact(const PointSet& ps) {
    return cgal_impl::delaunay2<Epick>(ps);
}
VoronoiResult voronoi2Inexact(const PointSet& ps, double margin) {
    return cgal_impl::voronoi2<Epick>(ps, margin);
}
std::size_t bareHullInexact(const PointSet& ps) {
    return cgal_impl::bareHullVertexCount<Epick>(ps);
}

}  // namespace nb::ops::detail

namespace nb::ops {

// The dispatchers live here so the library needs no third file that sees the kernels.
HullResult convexHull(const PointSet& points, Kernel kernel) {
    return kernel == Kernel::Exact ? detail::convexHullExact(points)
                                   : detail::convexHullInexact(points);
}

TetrahedralizationResult delaunay3(const PointSet& points, Kernel kernel) {
    return kernel == Kernel::Exact ? detail::delaunay3Exact(points)
                                   : detail::delaunay3Inexact(points);
}

TriangulationResult delaunay2(const PointSet& points, Kernel kernel) {
    return kernel == Kernel::Exact ? detail::delaunay2Exact(points)
                                   : detail::delaunay2Inexact(points);
}

VoronoiResult voronoi2(const PointSet& points, Kernel kernel, double marginFraction) {
    return kernel == Kernel::Exact ? detail::voronoi2Exact(points, marginFraction)
                                   : detail::voronoi2Inexact(points, marginFraction);
}

std::size_t bareCgalHullVertexCount(const PointSet& points, Kernel kernel) {
    return kernel == Kernel::Exact ? detail::bareHullExact(points)
                                   : detail::bareHullInexact(points);
}

double bareCgalRandomPointsInCube(std::size_t count, std::uint64_t seed) {
    using Point = detail::Epick::Point_3;
    CGAL::Random random(static_cast<unsigned int>(seed));
    CGAL::Random_points_in_cube_3<Point> generator(1.0, random);
    std::vector<Point> points;
    points.reserve(count);
    std::copy_n(generator, count, std::back_inserter(points));
    double sum = 0.0;
    for (const Point& p : points) {
        sum += p.x();
    }
    return sum;
}

}  // namespace nb::ops
