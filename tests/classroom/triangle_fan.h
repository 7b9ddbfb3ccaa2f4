// The lecture tests' world: a fan of `n` triangles around the origin, its rim at radius 1
// (lifted by `wobble` * sin(3a) out of the z = 0 plane, so a tilted view shades it).
#pragma once

#include <cmath>

#include "nb/nb.h"

namespace nb::testsupport {

inline Graph triangleFan(int n, double wobble = 0.0) {
    Graph g;
    const VertexId centre = g.addVertex(Vec3{0, 0, 0});
    VertexId first{}, previous{};
    for (int i = 0; i < n; ++i) {
        const double a = 6.283185307179586 * i / n;
        const VertexId v = g.addVertex(Vec3{std::cos(a), std::sin(a), wobble * std::sin(3 * a)});
        if (i == 0)
            first = v;
        else
            g.addFace({centre, previous, v});
        previous = v;
    }
    g.addFace({centre, previous, first});
    return g;
}

}  // namespace nb::testsupport
