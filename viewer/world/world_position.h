#pragma once

#include "viewer/world/world.h"

#include <glm/vec3.hpp>

namespace nb::viewer {

/// A point in mesh coordinates in world space: the mesh's scale and offset applied.
glm::dvec3 worldPointOf(const Mesh& mesh, const glm::dvec3& meshPoint);

/// The world-space position of a vertex slot.
glm::dvec3 worldPositionOf(const Mesh& mesh, Slot vertex);

}  // namespace nb::viewer
