#pragma once
// A viewer world holding one triangle mesh (a torus of torus_mesh.h), for the benchmarks
// that render in this process.

#include <cstdint>
#include <span>
#include <string>

#include "viewer/world/world.h"

namespace nb::bench {

/// Creates mesh 1 of a bench client in `world` with `properties` and the triangles over
/// `positions` (x, y, z per vertex). Returns an error message, empty on success.
inline std::string addTriangleMesh(viewer::World& world, std::span<const double> positions,
                                   std::span<const std::uint32_t> triangles,
                                   const viewer::MeshPropertiesUpdate& properties) {
    const viewer::MeshKey key{viewer::ClientInstance{1}, 1};
    world.clientConnected(key.owner, "nubuck-bench");
    if (auto e = world.createMesh(key, properties))
        return "createMesh: " + e->message;
    viewer::GraphDiffView diff;
    diff.reset = true;
    diff.addedVertices.positions = positions;
    diff.addedFaces.uniformSize = 3;
    diff.addedFaces.vertexIds = triangles;
    if (auto e = world.applyGraphDiff(key, diff))
        return "applyGraphDiff: " + e->message;
    return {};
}

}  // namespace nb::bench
