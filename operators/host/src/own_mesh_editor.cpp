#include "own_mesh_editor.h"

namespace nb::ops {

void OwnMeshEditor::enableFor(Session& session, MeshId mesh) {
    session.enableVertexEditor(mesh, true, 0, VertexEditorScope::EditMode);
}

void OwnMeshEditor::vertexEdited(OperatorContext& context, const VertexEditedEvent& event) {
    if (event.reason != EditReason::EndDrag || !context.owns(event.owner)) {
        return;
    }
    const EntityRef entity{EntityKind::Mesh, event.mesh.value(), 0};
    auto snapshot = context.session().trySnapshot(std::span(&entity, 1));
    if (!snapshot) {
        context.warning("Vertex edit: cannot query the moved mesh: " + snapshot.error().describe());
        return;
    }
    if (snapshot.value().meshes.empty()) {
        return;  // deleted meanwhile
    }
    Graph& graph = snapshot.value().meshes.front().graph;
    context.session().updateMesh(event.mesh, graph);
    std::string how = "by mouse";
    if (event.exactOffset) {
        const nb::ExactPoint3& d = *event.exactOffset;
        how = "by (" + d.x.text() + ", " + d.y.text() + ", " + d.z.text() + ") exactly";
    }
    context.info("Moved " + std::to_string(event.vertices.size()) +
                 (event.vertices.size() == 1 ? " vertex" : " vertices") + " of mesh " +
                 std::to_string(event.mesh.value()) + " " + how);
}

}  // namespace nb::ops
