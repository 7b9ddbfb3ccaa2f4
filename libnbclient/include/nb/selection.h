/// \file
/// nb::Selection: what the user has selected in the viewer.
/// \ingroup queries
#pragma once

#include <vector>

#include "nb/element_kind.h"
#include "nb/ids.h"

namespace nb {

/// \addtogroup queries
/// @{

/// Selected vertices of one mesh (of any client; `owner` 0 = this session).
struct SelectedVertices {
    /// The mesh.
    MeshId mesh{};
    /// The mesh's owner; 0 means this session.
    ClientInstance owner = 0;
    /// The selected vertices, in the order the user selected them.
    std::vector<VertexId> vertices{};
    friend bool operator==(const SelectedVertices&, const SelectedVertices&) = default;
};

/// The viewer's selection: whole entities (object mode) and vertices (edit mode).
struct Selection {
    /// Selected entities, in selection order.
    std::vector<EntityRef> entities{};
    /// Selected vertices, per mesh.
    std::vector<SelectedVertices> vertices{};
    friend bool operator==(const Selection&, const Selection&) = default;
};

/// @}

}  // namespace nb
