// Kinds of graph elements and of world entities.
#pragma once

#include <cstdint>

#include "nb/ids.h"

namespace nb {

enum class ElementKind : std::uint8_t { Vertex, Edge, Face };

enum class EntityKind : std::uint8_t { Mesh, Text, TransformGizmo };

/// An entity of any client, as reported by selections and snapshots. `owner` is the
/// creating client's instance; 0 means this session.
struct EntityRef {
    EntityKind kind = EntityKind::Mesh;
    std::uint32_t id = 0;
    ClientInstance owner = 0;

    friend bool operator==(const EntityRef&, const EntityRef&) = default;
};

}  // namespace nb
