#pragma once
// A unit cube as a client sends it, for tests that fill a World directly: 8 vertices at
// +-0.5, 6 quads counter-clockwise seen from outside, their 12 edges implied.

#include <cstdint>

#include "viewer/world/graph_diff.h"

namespace nb::testing {

inline viewer::GraphDiffView unitCubeDiff() {
    static const double positions[] = {-0.5, -0.5, -0.5, 0.5,  -0.5, -0.5, 0.5, 0.5,
                                       -0.5, -0.5, 0.5,  -0.5, -0.5, -0.5, 0.5, 0.5,
                                       -0.5, 0.5,  0.5,  0.5,  0.5,  -0.5, 0.5, 0.5};
    static const std::uint32_t cycles[] = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                                           2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3};
    viewer::GraphDiffView diff;
    diff.reset = true;
    diff.addedVertices.positions = positions;
    diff.addedFaces.uniformSize = 4;
    diff.addedFaces.vertexIds = cycles;
    return diff;
}

}  // namespace nb::testing
