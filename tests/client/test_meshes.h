// Meshes and wire helpers shared by the client tests and the benchmark.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "graph_encoder.h"
#include "nb/graph.h"
#include "nubuck/v1/envelope.pb.h"

namespace nb::test {

/// A closed triangulated torus: rings * segments vertices, twice as many triangles, every
/// face counter-clockwise seen from outside. Built face by face, so edges are implicit.
inline Graph makeTorus(std::uint32_t rings, std::uint32_t segments) {
    Graph g;
    const double pi = 3.14159265358979323846;
    for (std::uint32_t i = 0; i < rings; ++i) {
        double u = 2 * pi * i / rings;
        for (std::uint32_t j = 0; j < segments; ++j) {
            double v = 2 * pi * j / segments;
            g.addVertex(Vec3{(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u),
                             std::sin(v)});
        }
    }
    auto at = [&](std::uint32_t i, std::uint32_t j) {
        return VertexId{(i % rings) * segments + (j % segments)};
    };
    for (std::uint32_t i = 0; i < rings; ++i) {
        for (std::uint32_t j = 0; j < segments; ++j) {
            g.addFace({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            g.addFace({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return g;
}

/// Applies wire frames (serialized envelopes) to a graph the way a viewer would.
inline Result<void> applyFrames(Graph& graph, const std::vector<std::string>& frames) {
    for (const std::string& frame : frames) {
        nubuck::v1::Envelope envelope;
        if (!envelope.ParseFromString(frame) || !envelope.has_graph_diff()) {
            return Error{ErrorCode::Protocol, "not a graph_diff frame", {}, 0};
        }
        if (auto ok = detail::applyGraphDiff(graph, envelope.graph_diff()); !ok)
            return ok;
    }
    return {};
}

inline std::size_t totalBytes(const std::vector<std::string>& frames) {
    std::size_t n = 0;
    for (const auto& f : frames)
        n += f.size();
    return n;
}

}  // namespace nb::test
