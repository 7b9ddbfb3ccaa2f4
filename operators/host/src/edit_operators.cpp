#include "edit_operators.h"
#include "own_mesh_editor.h"

#include <cmath>

#include "nb/ops/graph_conversion.h"
#include "nb/ops/graph_editing.h"
#include "nb/ops/operator_ids.h"

namespace nb::ops {
namespace {

const char* kOthersNote =
    "a client may change only the entities it created (Join makes an own copy)";

std::string entityName(const EntityRef& e) {
    return std::string(e.kind == EntityKind::Text ? "text " : "mesh ") + std::to_string(e.id);
}

}  // namespace

// ---- Delete -----------------------------------------------------------------------------

OperatorSpec DeleteOperator::spec() const {
    return {Menu::Object,       "Delete", "X; Delete",
            OperatorKind::Mesh, "",       "Deletes the selected meshes and texts"};
}

InvokeOutcome DeleteOperator::invoke(OperatorContext& context) {
    auto found = context.selection();
    if (auto* reason = std::get_if<std::string>(&found)) {
        return InvokeOutcome::declined(*reason);
    }
    const Selection& selection = std::get<Selection>(found);
    if (selection.entities.empty()) {
        return InvokeOutcome::declined("nothing is selected: select the meshes to delete");
    }
    std::size_t deleted = 0;
    std::vector<std::string> others;
    for (const EntityRef& e : selection.entities) {
        if (!context.owns(e.owner)) {
            others.push_back(entityName(e));
        } else if (e.kind == EntityKind::Mesh) {
            context.session().destroy(MeshId(e.id));
            ++deleted;
        } else if (e.kind == EntityKind::Text) {
            context.session().destroy(TextId(e.id));
            ++deleted;
        }
    }
    std::string list;
    for (const auto& name : others) {
        list += (list.empty() ? "" : ", ") + name;
    }
    if (deleted == 0) {
        return InvokeOutcome::declined("the selection belongs to other clients (" + list +
                                       "): " + kOthersNote);
    }
    if (!others.empty()) {
        context.warning("Delete: kept " + list + " of other clients: " + kOthersNote);
    }
    context.info("Delete: deleted " + std::to_string(deleted) +
                 (deleted == 1 ? " entity" : " entities"));
    return InvokeOutcome::done();
}

// ---- Join -------------------------------------------------------------------------------

OperatorSpec JoinOperator::spec() const {
    return {Menu::Object, "Join",
            "J",          OperatorKind::Mesh,
            "",           "One new mesh holding the selected meshes, in world coordinates"};
}

InvokeOutcome JoinOperator::invoke(OperatorContext& context) {
    auto found = context.selectedMeshes();
    if (auto* reason = std::get_if<std::string>(&found)) {
        return InvokeOutcome::declined(*reason);
    }
    const auto& meshes = std::get<std::vector<SelectedMesh>>(found);
    std::vector<InputMesh> inputs;
    RenderMode mode = RenderMode::None;
    for (const auto& m : meshes) {
        inputs.push_back({&m.graph, m.properties, {}});
        mode = mode | m.properties.renderMode.value_or(RenderMode::All);
    }
    MeshProperties properties;
    properties.name = meshes.size() == 1 ? meshes.front().name + " (joined)" : "Joined";
    properties.renderMode = mode;
    Graph joined = joinedGraph(inputs);
    const MeshId made = context.session().createMesh(joined, properties);
    OwnMeshEditor::enableFor(context.session(), made);
    _made.insert(made);
    context.info("Join: " + std::to_string(meshes.size()) + " meshes into one with " +
                 std::to_string(joined.vertexCount()) + " vertices, " +
                 std::to_string(joined.edgeCount()) + " edges, " +
                 std::to_string(joined.faceCount()) + " faces");
    return InvokeOutcome::done();
}

// ---- Transform --------------------------------------------------------------------------

OperatorSpec TransformOperator::spec() const {
    return {Menu::Object,
            "Transform",
            "T",
            OperatorKind::Mesh,
            "",
            "Translates and scales the selected meshes live; Apply bakes it into the vertices"};
}

Panel TransformOperator::panel() const {
    Panel p;
    p.decimalSpinBox(WidgetId(widgets::kTranslateX), "Translate x", 0.0, -1e6, 1e6, 0.1, 3)
        .decimalSpinBox(WidgetId(widgets::kTranslateY), "Translate y", 0.0, -1e6, 1e6, 0.1, 3)
        .decimalSpinBox(WidgetId(widgets::kTranslateZ), "Translate z", 0.0, -1e6, 1e6, 0.1, 3)
        .decimalSpinBox(WidgetId(widgets::kScaleX), "Scale x", 1.0, 0.001, 1e6, 0.1, 3)
        .decimalSpinBox(WidgetId(widgets::kScaleY), "Scale y", 1.0, 0.001, 1e6, 0.1, 3)
        .decimalSpinBox(WidgetId(widgets::kScaleZ), "Scale z", 1.0, 0.001, 1e6, 0.1, 3)
        .button(WidgetId(widgets::kApplyTransformation), "Apply transformation")
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

std::string TransformOperator::retarget(OperatorContext& context, const Selection& selection) {
    std::vector<MeshId> targets;
    std::vector<EntityRef> own;
    std::string others;
    for (const EntityRef& e : selection.entities) {
        if (e.kind != EntityKind::Mesh) {
            continue;
        }
        if (context.owns(e.owner)) {
            targets.push_back(MeshId(e.id));
            own.push_back(EntityRef{EntityKind::Mesh, e.id, 0});
        } else {
            others += (others.empty() ? "" : ", ") + entityName(e);
        }
    }
    if (!others.empty()) {
        context.warning("Transform: leaves " + others + " of other clients alone: " + kOthersNote);
    }
    if (targets.empty()) {
        return selection.entities.empty() ? "nothing is selected: select the meshes to transform"
                                          : "no selected mesh belongs to this operator's client (" +
                                                others + "): " + kOthersNote;
    }
    _targets = std::move(targets);
    // The panel starts from the first mesh's transform.
    _position = nb::Vec3{0, 0, 0};
    _scale = nb::Vec3{1, 1, 1};
    if (auto snapshot = context.session().trySnapshot(std::span(own.data(), 1));
        snapshot && !snapshot.value().meshes.empty()) {
        const MeshProperties& p = snapshot.value().meshes.front().properties;
        _position = p.worldPosition.value_or(_position);
        _scale = p.worldScale.value_or(_scale);
    }
    return {};
}

void TransformOperator::showValues(OperatorContext& context) {
    const std::pair<std::uint32_t, double> values[] = {
        {widgets::kTranslateX, _position.x}, {widgets::kTranslateY, _position.y},
        {widgets::kTranslateZ, _position.z}, {widgets::kScaleX, _scale.x},
        {widgets::kScaleY, _scale.y},        {widgets::kScaleZ, _scale.z}};
    for (const auto& [widget, value] : values) {
        WidgetUpdate update;
        update.value = value;
        context.session().updateWidget(id(), WidgetId(widget), update);
    }
    setStatus(context, WidgetId(widgets::kStatus),
              std::to_string(_targets.size()) + (_targets.size() == 1 ? " mesh" : " meshes"));
}

InvokeOutcome TransformOperator::invoke(OperatorContext& context) {
    auto found = context.selection();
    if (auto* reason = std::get_if<std::string>(&found)) {
        return InvokeOutcome::declined(*reason);
    }
    if (std::string reason = retarget(context, std::get<Selection>(found)); !reason.empty()) {
        return InvokeOutcome::declined(reason);
    }
    showValues(context);
    return InvokeOutcome::done();
}

void TransformOperator::selectionChanged(OperatorContext& context, const Selection& selection) {
    if (std::string reason = retarget(context, selection); !reason.empty()) {
        _targets.clear();  // the spin boxes move nothing until a mesh is selected again
        setStatus(context, WidgetId(widgets::kStatus), reason);
        return;
    }
    showValues(context);
}

void TransformOperator::widgetChanged(OperatorContext& context, const WidgetEvent& event) {
    const std::uint32_t widget = event.widget.value();
    if (widget == widgets::kApplyTransformation) {
        for (MeshId mesh : _targets) {
            context.session().applyTransformation(mesh);
        }
        _position = nb::Vec3{0, 0, 0};
        _scale = nb::Vec3{1, 1, 1};
        showValues(context);
        return;
    }
    const auto* value = std::get_if<double>(&event.value);
    if (!value || !std::isfinite(*value)) {
        return;
    }
    double* fields[] = {&_position.x, &_position.y, &_position.z, &_scale.x, &_scale.y, &_scale.z};
    if (widget < widgets::kTranslateX || widget > widgets::kScaleZ ||
        (widget >= widgets::kScaleX && !(*value > 0.0))) {
        return;
    }
    *fields[widget - widgets::kTranslateX] = *value;
    for (MeshId mesh : _targets) {
        if (widget <= widgets::kTranslateZ) {
            context.session().setWorldPosition(mesh, _position);
        } else {
            context.session().setWorldScale(mesh, _scale);
        }
    }
}

// ---- Merge Vertices ---------------------------------------------------------------------

OperatorSpec MergeVerticesOperator::spec() const {
    return {Menu::Vertex,
            "Merge Vertices",
            "M",
            OperatorKind::Vertex,
            "",
            "Merges the second selected vertex into the first, keeping the incident faces"};
}

InvokeOutcome MergeVerticesOperator::invoke(OperatorContext& context) {
    auto found = context.selection();
    if (auto* reason = std::get_if<std::string>(&found)) {
        return InvokeOutcome::declined(*reason);
    }
    const Selection& selection = std::get<Selection>(found);
    std::size_t count = 0;
    const SelectedVertices* chosen = nullptr;
    for (const SelectedVertices& sv : selection.vertices) {
        count += sv.vertices.size();
        if (!sv.vertices.empty()) {
            chosen = &sv;
        }
    }
    if (count != 2) {
        return InvokeOutcome::declined(
            "select exactly two vertices of one mesh in edit mode (Tab), " + std::to_string(count) +
            " selected");
    }
    if (chosen->vertices.size() != 2) {
        return InvokeOutcome::declined("the two selected vertices are in different meshes");
    }
    const std::string name = "mesh " + std::to_string(chosen->mesh.value());
    if (!context.owns(chosen->owner)) {
        return InvokeOutcome::declined(name + " belongs to another client: " + kOthersNote);
    }
    const VertexId keep = chosen->vertices[0];  // the first selected keeps its position
    const VertexId remove = chosen->vertices[1];
    const EntityRef entity{EntityKind::Mesh, chosen->mesh.value(), 0};
    auto snapshot = context.session().trySnapshot(std::span(&entity, 1));
    if (!snapshot) {
        return InvokeOutcome::declined("cannot query the world: " + snapshot.error().describe());
    }
    if (snapshot.value().meshes.empty()) {
        return InvokeOutcome::declined(name + " no longer exists");
    }
    Graph& graph = snapshot.value().meshes.front().graph;
    if (!graph.contains(keep) || !graph.contains(remove)) {
        return InvokeOutcome::declined("the selected vertices no longer exist");
    }
    const MergeOutcome outcome = mergeVertices(graph, keep, remove);
    context.session().updateMesh(chosen->mesh, graph);
    context.info("Merge Vertices: vertex " + std::to_string(remove.value()) + " into " +
                 std::to_string(keep.value()) + " of " + name + ": " +
                 std::to_string(outcome.edgesAdded) + " edges added, " +
                 std::to_string(outcome.facesKept) + " faces kept, " +
                 std::to_string(outcome.facesCollapsed) + " collapsed");
    if (outcome.facesDropped > 0) {
        context.warning("Merge Vertices: dropped " + std::to_string(outcome.facesDropped) +
                        " faces that the merge would make overlap (non-manifold)");
    }
    return InvokeOutcome::done();
}

}  // namespace nb::ops
