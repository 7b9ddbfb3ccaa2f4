#pragma once
// The benchmark's test mesh: a closed triangulated torus on an n x m grid. It has exactly
// n*m vertices and 2*n*m triangles (so 1,000,000 vertices give 2,000,000 faces), every
// directed edge used by exactly one face, and no degenerate triangles.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "nb/graph.h"

namespace nb::bench {

struct TorusGrid {
    std::uint32_t n = 0;  // around the tube's centre line
    std::uint32_t m = 0;  // around the tube

    // The grid closest to `vertices` vertices with n ~ 2m (keeps triangles well shaped).
    static TorusGrid withVertices(std::size_t vertices) {
        TorusGrid g;
        g.m = std::max<std::uint32_t>(3, std::uint32_t(std::lround(std::sqrt(vertices / 2.0))));
        g.n = std::max<std::uint32_t>(3, std::uint32_t((vertices + g.m - 1) / g.m));
        return g;
    }
    // ... and the one closest to `triangles` triangles.
    static TorusGrid withTriangles(std::size_t triangles) { return withVertices(triangles / 2); }

    std::size_t vertexCount() const { return std::size_t(n) * m; }
    std::size_t triangleCount() const { return 2 * vertexCount(); }

    std::uint32_t index(std::uint32_t i, std::uint32_t j) const { return (i % n) * m + (j % m); }

    // x, y, z per vertex.
    std::vector<double> positions() const {
        std::vector<double> out;
        out.reserve(3 * vertexCount());
        const double pi = 3.14159265358979323846;
        for (std::uint32_t i = 0; i < n; ++i) {
            const double u = 2.0 * pi * i / n;
            for (std::uint32_t j = 0; j < m; ++j) {
                const double v = 2.0 * pi * j / m;
                const double r = 2.0 + 0.7 * std::cos(v);
                out.push_back(r * std::cos(u));
                out.push_back(r * std::sin(u));
                out.push_back(0.7 * std::sin(v));
            }
        }
        return out;
    }

    // Three vertex indices per triangle, counter-clockwise seen from outside.
    std::vector<std::uint32_t> triangles() const {
        std::vector<std::uint32_t> out;
        out.reserve(3 * triangleCount());
        for (std::uint32_t i = 0; i < n; ++i) {
            for (std::uint32_t j = 0; j < m; ++j) {
                const std::uint32_t a = index(i, j), b = index(i + 1, j);
                const std::uint32_t c = index(i + 1, j + 1), d = index(i, j + 1);
                out.insert(out.end(), {a, b, c, a, c, d});
            }
        }
        return out;
    }

    // The same mesh as an nb::Graph (vertex ids = indices).
    nb::Graph graph() const {
        nb::Graph g;
        const std::vector<double> p = positions();
        for (std::size_t k = 0; k < p.size(); k += 3)
            g.addVertex(nb::Vec3{p[k], p[k + 1], p[k + 2]});
        const std::vector<std::uint32_t> t = triangles();
        for (std::size_t k = 0; k < t.size(); k += 3)
            g.addFace({nb::VertexId{t[k]}, nb::VertexId{t[k + 1]}, nb::VertexId{t[k + 2]}});
        return g;
    }
};

// Median of a non-empty sample (copies it).
inline double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t k = values.size() / 2;
    return values.size() % 2 ? values[k] : 0.5 * (values[k - 1] + values[k]);
}

}  // namespace nb::bench
