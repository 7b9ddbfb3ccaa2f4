#include "builtin_operator.h"
#include "own_mesh_editor.h"

#include <map>

#include "nb/ops/graph_conversion.h"

namespace nb::ops {

std::variant<Selection, std::string> OperatorContext::selection(
    const std::optional<Selection>& known) {
    if (known) {
        return *known;
    }
    auto queried = _session.trySelection();
    if (!queried) {
        return "cannot query the selection: " + queried.error().describe();
    }
    return queried.value();
}

std::variant<std::vector<SelectedMesh>, std::string> OperatorContext::selectedMeshes(
    const std::set<MeshId>& exclude, const std::optional<Selection>& known) {
    auto found = this->selection(known);
    if (auto* reason = std::get_if<std::string>(&found)) {
        return *reason;
    }
    const Selection& selection = std::get<Selection>(found);
    // (owner, mesh id) -> selected vertices (empty = the whole mesh).
    std::map<std::pair<ClientInstance, std::uint32_t>, std::vector<VertexId>> wanted;
    // Owner 0 means this session; a viewer may also name this session's own instance.
    const ClientInstance self = _session.clientInstance();
    auto normal = [self](ClientInstance owner) { return owner == self ? 0 : owner; };
    auto ours = [&](ClientInstance owner, std::uint32_t id) {
        return normal(owner) == 0 && exclude.count(MeshId(id)) > 0;
    };
    for (const auto& e : selection.entities) {
        if (e.kind == EntityKind::Mesh && !ours(e.owner, e.id)) {
            wanted[{normal(e.owner), e.id}];
        }
    }
    if (wanted.empty()) {
        for (const auto& sv : selection.vertices) {
            if (!sv.vertices.empty() && !ours(sv.owner, sv.mesh.value())) {
                wanted[{normal(sv.owner), sv.mesh.value()}] = sv.vertices;
            }
        }
    }
    if (wanted.empty()) {
        return std::string(selection.entities.empty() && selection.vertices.empty()
                               ? "nothing is selected: select the meshes to work on"
                               : "only this operator's own results are selected: select "
                                 "input meshes");
    }
    std::vector<EntityRef> entities;
    for (const auto& entry : wanted)
        entities.push_back(EntityRef{EntityKind::Mesh, entry.first.second, entry.first.first});
    auto snapshot = _session.trySnapshot(entities);
    if (!snapshot) {
        return "cannot query the world: " + snapshot.error().describe();
    }
    std::vector<SelectedMesh> out;
    for (auto& m : snapshot.value().meshes) {
        const auto it = wanted.find({normal(m.owner), m.mesh.value()});
        if (it == wanted.end()) {
            continue;
        }
        SelectedMesh s;
        s.entity = EntityRef{EntityKind::Mesh, m.mesh.value(), m.owner};
        s.name = m.properties.name.value_or("mesh " + std::to_string(m.mesh.value()));
        s.graph = std::move(m.graph);
        s.properties = m.properties;
        s.vertices = it->second;
        out.push_back(std::move(s));
    }
    if (out.empty()) {
        return std::string("the selected meshes no longer exist");
    }
    return out;
}

std::variant<PointSet, std::string> OperatorContext::selectedPoints(
    const std::set<MeshId>& exclude, const std::optional<Selection>& known) {
    auto meshes = selectedMeshes(exclude, known);
    if (auto* reason = std::get_if<std::string>(&meshes)) {
        return *reason;
    }
    const auto& selected = std::get<std::vector<SelectedMesh>>(meshes);
    std::vector<InputMesh> inputs;
    for (const auto& m : selected) {
        inputs.push_back({&m.graph, m.properties, m.vertices});
    }
    PointSet points = worldPoints(inputs);
    if (points.size() == 0) {
        return std::string("the selected meshes have no vertices");
    }
    return points;
}

void ResultMesh::show(Session& session, Graph& graph) {
    if (!_mesh) {
        MeshProperties properties;
        properties.name = _name;
        properties.renderMode = _mode;
        _mesh = session.createMesh(graph, properties);
        OwnMeshEditor::enableFor(session, *_mesh);
        return;
    }
    session.updateMesh(*_mesh, graph);
}

void ResultMesh::setName(Session& session, std::string name) {
    if (name == _name) {
        return;
    }
    _name = std::move(name);
    if (_mesh) {
        session.setName(*_mesh, _name);
    }
}

}  // namespace nb::ops
