#pragma once

#include "builtin_operator.h"

namespace nb::ops {

/// The operator host's side of editing its own meshes' vertices in the viewer's edit
/// mode. Every mesh the host's operators make gets an edit-mode vertex editor
/// (enableFor), so the viewer's vertex drags, G grabs and typed moves reach these meshes;
/// a finished move (EndDrag) becomes the host's own: it takes the moved graph from the
/// viewer, exact coordinates included (a typed decimal move arrives exact), and sends it
/// as its mesh's graph, so what the host re-sends after a reconnect and what its editing
/// operators start from is the moved mesh.
class OwnMeshEditor {
public:
    /// Lets the user move `mesh`'s vertices in edit mode. Expects a mesh of `session`.
    static void enableFor(Session& session, MeshId mesh);

    /// A vertex edit reported by the viewer; acts on the EndDrag of this host's meshes.
    void vertexEdited(OperatorContext& context, const VertexEditedEvent& event);
};

}  // namespace nb::ops
