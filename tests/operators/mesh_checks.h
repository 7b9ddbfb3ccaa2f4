#pragma once

// Structural checks shared by the geometry tests.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>

#include "exact_check.h"
#include "nb/ops/poly_mesh.h"

namespace nb::ops::test {

// Every directed edge appears once and its reverse once: a closed, consistently
// oriented surface.
inline ::testing::AssertionResult isClosedAndOriented(const PolyMesh& m) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& f : m.faces) {
        for (std::size_t k = 0; k < f.size(); ++k) {
            if (++directed[{f[k], f[(k + 1) % f.size()]}] > 1) {
                return ::testing::AssertionFailure() << "directed edge " << f[k] << "->"
                                                     << f[(k + 1) % f.size()] << " used twice";
            }
        }
    }
    for (const auto& [e, n] : directed) {
        if (!directed.count({e.second, e.first})) {
            return ::testing::AssertionFailure()
                   << "edge " << e.first << "->" << e.second << " has no opposite";
        }
    }
    return ::testing::AssertionSuccess();
}

inline long eulerCharacteristic(const PolyMesh& m) {
    return static_cast<long>(m.vertexCount()) - static_cast<long>(m.edgeCount()) +
           static_cast<long>(m.faces.size());
}

// Every face is exactly planar and strictly convex with all mesh vertices on or behind
// its plane, and its normal points away from `inside` points: a convex polyhedron.
// `points` are extra points that must lie inside or on the surface.
inline ::testing::AssertionResult isConvexPolyhedron(const PolyMesh& m,
                                                     const std::vector<Q3>& points) {
    for (std::size_t fi = 0; fi < m.faces.size(); ++fi) {
        const auto& f = m.faces[fi];
        const Q3 a = exactOf(m, f[0]);
        // Newell-free exact normal: take the first corner that is not collinear.
        Q3 normal{0, 0, 0};
        for (std::size_t k = 1; k + 1 < f.size(); ++k) {
            normal = cross(sub(exactOf(m, f[k]), a), sub(exactOf(m, f[k + 1]), a));
            if (normal[0] != 0 || normal[1] != 0 || normal[2] != 0) {
                break;
            }
        }
        if (normal[0] == 0 && normal[1] == 0 && normal[2] == 0) {
            return ::testing::AssertionFailure() << "face " << fi << " is degenerate";
        }
        for (auto v : f) {
            if (dot(normal, sub(exactOf(m, v), a)) != 0) {
                return ::testing::AssertionFailure() << "face " << fi << " is not planar";
            }
        }
        for (std::size_t k = 0; k < f.size(); ++k) {
            const Q3 p = exactOf(m, f[k]);
            const Q3 n = exactOf(m, f[(k + 1) % f.size()]);
            const Q3 nn = exactOf(m, f[(k + 2) % f.size()]);
            if (sgn(dot(cross(sub(n, p), sub(nn, n)), normal)) <= 0) {
                return ::testing::AssertionFailure()
                       << "face " << fi << " is not strictly convex at corner " << k;
            }
        }
        for (std::uint32_t v = 0; v < m.vertexCount(); ++v) {
            if (dot(normal, sub(exactOf(m, v), a)) > 0) {
                return ::testing::AssertionFailure()
                       << "vertex " << v << " lies outside face " << fi;
            }
        }
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (dot(normal, sub(points[i], a)) > 0) {
                return ::testing::AssertionFailure()
                       << "input point " << i << " lies outside face " << fi;
            }
        }
    }
    return ::testing::AssertionSuccess();
}

}  // namespace nb::ops::test
