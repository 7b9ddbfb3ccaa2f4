/// \file
/// Kinds of graph elements and of world entities.
/// \ingroup entities
#pragma once

#include <cstdint>

#include "nb/ids.h"

namespace nb {

/// \addtogroup entities
/// @{

/// The kinds of elements of an nb::Graph.
enum class ElementKind : std::uint8_t { Vertex, Edge, Face };

/// The kinds of entities of the viewer's world.
enum class EntityKind : std::uint8_t { Mesh, Text, TransformGizmo };

/// An entity of any client, as reported by selections and snapshots. `owner` is the
/// creating client's instance; 0 means this session.
struct EntityRef {
    /// Mesh, text or transform gizmo.
    EntityKind kind = EntityKind::Mesh;
    /// The entity's id within its owner (a MeshId's or TextId's value).
    std::uint32_t id = 0;
    /// The owning client; 0 means this session.
    ClientInstance owner = 0;

    friend bool operator==(const EntityRef&, const EntityRef&) = default;
};

/// @}

}  // namespace nb
