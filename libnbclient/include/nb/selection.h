// nb::Selection: what the user has selected in the viewer.
#pragma once

#include <vector>

#include "nb/element_kind.h"
#include "nb/ids.h"

namespace nb {

/// Selected vertices of one mesh (of any client; `owner` 0 = this session).
struct SelectedVertices {
    MeshId mesh;
    ClientInstance owner = 0;
    std::vector<VertexId> vertices;
    friend bool operator==(const SelectedVertices&, const SelectedVertices&) = default;
};

/// The viewer's selection: whole entities (object mode) and vertices (edit mode).
struct Selection {
    std::vector<EntityRef> entities;
    std::vector<SelectedVertices> vertices;
    friend bool operator==(const Selection&, const Selection&) = default;
};

}  // namespace nb
