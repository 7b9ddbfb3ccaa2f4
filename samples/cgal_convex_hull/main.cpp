// cgal_convex_hull: an ordinary CGAL program (exact kernel) that computes the convex hull
// of random points. The lines marked "Nubuck" are all it takes to watch it in the
// viewer: its input, its hull and a label. It then waits until the viewer is closed
// (or returns at once with --no-wait).
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/point_generators_3.h>

#include <cstdio>
#include <cstring>
#include <iterator>
#include <vector>

#include "nb/cgal/point_range.h"   // Nubuck
#include "nb/cgal/polyhedron_3.h"  // Nubuck
#include "nb/nb.h"                 // Nubuck

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;

int main(int argc, char** argv) {
    const bool wait = !(argc > 1 && std::strcmp(argv[1], "--no-wait") == 0);

    CGAL::Random random(42);
    CGAL::Random_points_in_cube_3<Point> generator(1.0, random);
    std::vector<Point> points;
    std::copy_n(generator, 200, std::back_inserter(points));

    Polyhedron hull;
    CGAL::convex_hull_3(points.begin(), points.end(), hull);
    std::printf("hull: %zu vertices, %zu faces\n", hull.size_of_vertices(), hull.size_of_facets());

    nb::Session viewer = nb::Session::connect({.clientName = "cgal_convex_hull"});  // Nubuck
    viewer.createMesh(nb::cgal::pointsToGraph(points),                              // Nubuck
                      {.name = "Input points", .renderMode = nb::RenderMode::Vertices});
    viewer.createMesh(nb::cgal::toGraph(hull),  // Nubuck
                      {.name = "Convex hull",
                       .renderMode = nb::RenderMode::All,
                       .transparencyMode = nb::TransparencyMode::BackFront,
                       .opacity = 0.6f});
    viewer.createText({.text = "convex hull of 200 points (exact kernel)",  // Nubuck
                       .worldPosition = nb::Vec3{-1, -1, 1.3}});
    if (nb::Result<void> synced = viewer.trySync(); !synced) {
        std::fprintf(stderr, "cgal_convex_hull: %s\n", synced.error().message.c_str());
        return 1;
    }
    std::printf("cgal_convex_hull: shown in the viewer at %s\n", viewer.endpoint().c_str());
    while (wait && viewer.isConnected())  // Nubuck: until the user closes the viewer
        viewer.processEvents(std::chrono::milliseconds{500});
    return 0;
}
