#include "viewer/world/world_position.h"

namespace nb::viewer {

glm::dvec3 worldPointOf(const Mesh& mesh, const glm::dvec3& meshPoint) {
    const MeshProperties& properties = mesh.properties();
    return meshPoint * properties.worldScale + properties.worldPosition;
}

glm::dvec3 worldPositionOf(const Mesh& mesh, Slot vertex) {
    return worldPointOf(mesh, mesh.graph().position(vertex));
}

}  // namespace nb::viewer
