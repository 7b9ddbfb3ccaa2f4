#include "viewer/tools/selection_tool.h"

#include "viewer/input/picking.h"

#include "viewer/core/viewer_core.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>

namespace nb::viewer::tools {
namespace {

// The selected vertices of a mesh, by slot order, with their positions (mesh coordinates).
void selectedVertices(const Mesh& mesh, std::vector<std::uint32_t>& ids,
                      std::vector<double>& positions) {
    ids.clear();
    positions.clear();
    const MeshGraph& graph = mesh.graph();
    const auto states = graph.vertexStates();
    const auto all = graph.positions();
    for (Slot s = 0; s < graph.vertexSlotCount(); ++s) {
        if ((states[s] & (kStateAlive | kStateSelected)) == (kStateAlive | kStateSelected)) {
            ids.push_back(graph.vertexIds()[s]);
            positions.insert(positions.end(), all.begin() + 3 * s, all.begin() + 3 * s + 3);
        }
    }
}

// The plane a drag moves in: with exactly one axis locked, the plane of the two free
// axes; otherwise the view plane. Either way the vertex stays under the cursor.
glm::dvec3 dragPlaneNormal(std::uint32_t axisFlags, const glm::vec3& viewDirection) {
    const std::uint32_t free = axisFlags & 7u;
    if (std::popcount(free) == 2) {
        glm::dvec3 normal(0.0);
        normal[std::countr_zero(~free & 7u)] = 1.0;
        if (std::abs(glm::dot(glm::dvec3(viewDirection), normal)) > 0.05) {
            return normal;
        }
    }
    return glm::dvec3(viewDirection);
}

}  // namespace

bool SelectionTool::press(const PickView& view, glm::vec2 cursorPx, bool shift) {
    _drag.reset();
    World& world = _core.world();
    // Vertex editors get the click first: a vertex of their mesh under the cursor counts
    // even when other meshes are drawn in front of it.
    for (const VertexEditorSpec& editor : _core.vertexEditors()) {
        const Mesh* mesh = editor.enabled ? world.mesh(editor.mesh) : nullptr;
        if (mesh && mesh->properties().visible) {
            if (const auto vertex = pickVertexOf(*mesh, view, cursorPx)) {
                return pressVertex(view, cursorPx, editor.mesh, *vertex, shift, editor.axisFlags);
            }
        }
    }
    if (_mode == Mode::Edit) {
        return pressInEditMode(view, cursorPx, shift);
    }
    const auto pick = _picker.pick(world, view, cursorPx);
    return applyMeshClick(pick ? std::optional(pick->mesh) : std::nullopt, shift);
}

bool SelectionTool::pressInEditMode(const PickView& view, glm::vec2 cursorPx, bool shift) {
    World& world = _core.world();
    // The vertex nearest the cursor among the selected meshes' vertices near it.
    std::optional<std::pair<MeshKey, VertexId>> hit;
    float nearestPx = 0.0f;
    for (const EntityKey& entity : world.selectedEntities()) {
        const Mesh* mesh = entity.kind == EntityKind::Mesh
                               ? world.mesh(MeshKey{entity.owner, entity.id})
                               : nullptr;
        if (!mesh || !mesh->properties().visible) {
            continue;
        }
        const auto vertex = pickVertexOf(*mesh, view, cursorPx);
        if (!vertex) {
            continue;
        }
        const auto px = input::projectToPixel(
            view.clipFromWorld,
            glm::vec3(worldPositionOf(*mesh, mesh->graph().vertexSlot(*vertex))), view.viewportPx);
        const float distancePx = px ? glm::length(glm::vec2(px->x, px->y) - cursorPx) : 0.0f;
        if (!hit || distancePx < nearestPx) {
            hit = {mesh->key(), *vertex};
            nearestPx = distancePx;
        }
    }
    const std::uint64_t before = world.revision();
    if (!shift) {
        // A plain click starts a new vertex selection, in whichever mesh it falls (a vertex
        // editor's selection is its client's business).
        for (const SelectedVertices& selected : world.selection().vertices) {
            if ((!hit || selected.mesh != hit->first) && !hasVertexEditor(selected.mesh)) {
                world.clearVertexSelection(selected.mesh);
            }
        }
    }
    if (hit) {
        clickVertex(hit->first, hit->second, shift);
    }
    return changedSince(before);
}

void SelectionTool::clickVertex(MeshKey key, VertexId vertex, bool shift) {
    World& world = _core.world();
    const Mesh* mesh = world.mesh(key);
    const Slot slot = mesh->graph().vertexSlot(vertex);
    const bool wasSelected = mesh->graph().vertexStates()[slot] & kStateSelected;
    if (shift) {
        world.setVerticesSelected(key, std::span(&vertex, 1), !wasSelected);
        return;
    }
    if (!wasSelected) {
        world.clearVertexSelection(key);
        world.setVerticesSelected(key, std::span(&vertex, 1), true);
    }
}

bool SelectionTool::hasVertexEditor(MeshKey mesh) const {
    const auto& editors = _core.vertexEditors();
    return std::any_of(editors.begin(), editors.end(), [mesh](const VertexEditorSpec& editor) {
        return editor.enabled && editor.mesh == mesh;
    });
}

bool SelectionTool::setMode(Mode mode) {
    if (mode == _mode) {
        return false;
    }
    release();
    _mode = mode;
    if (mode == Mode::Edit) {
        return false;
    }
    World& world = _core.world();
    const std::uint64_t before = world.revision();
    for (const SelectedVertices& selected : world.selection().vertices) {
        if (!hasVertexEditor(selected.mesh)) {
            world.clearVertexSelection(selected.mesh);
        }
    }
    return changedSince(before);
}

bool SelectionTool::selectAll() {
    World& world = _core.world();
    const std::uint64_t before = world.revision();
    if (_mode == Mode::Object) {
        for (const auto& [key, mesh] : world.meshes()) {
            world.setEntitySelected(EntityKey::mesh(key), true);
        }
    } else {
        std::vector<VertexId> live;
        for (const auto& [key, mesh] : world.meshes()) {
            if (!world.isSelected(EntityKey::mesh(key))) {
                continue;
            }
            const MeshGraph& graph = mesh->graph();
            live.clear();
            for (Slot s = 0; s < graph.vertexSlotCount(); ++s) {
                if (graph.vertexStates()[s] & kStateAlive) {
                    live.push_back(VertexId{graph.vertexIds()[s]});
                }
            }
            world.setVerticesSelected(key, live, true);
        }
    }
    return changedSince(before);
}

bool SelectionTool::selectNone() {
    World& world = _core.world();
    const std::uint64_t before = world.revision();
    if (_mode == Mode::Object) {
        world.clearEntitySelection();
    } else {
        for (const SelectedVertices& selected : world.selection().vertices) {
            if (world.isSelected(EntityKey::mesh(selected.mesh))) {
                world.clearVertexSelection(selected.mesh);
            }
        }
    }
    return changedSince(before);
}

bool SelectionTool::applyMeshClick(std::optional<MeshKey> mesh, bool shift) {
    World& world = _core.world();
    const std::uint64_t before = world.revision();
    if (!mesh) {
        if (!shift) {
            world.clearEntitySelection();
        }
    } else if (shift) {
        const EntityKey entity = EntityKey::mesh(*mesh);
        world.setEntitySelected(entity, !world.isSelected(entity));
    } else {
        const EntityKey entity = EntityKey::mesh(*mesh);
        if (world.selectedEntities().size() != 1 || !world.isSelected(entity)) {
            world.clearEntitySelection();
            world.setEntitySelected(entity, true);
        }
    }
    return changedSince(before);
}

bool SelectionTool::pressVertex(const PickView& view, glm::vec2 cursorPx, MeshKey key,
                                VertexId vertex, bool shift, std::uint32_t axisFlags) {
    World& world = _core.world();
    const Mesh* mesh = world.mesh(key);
    const Slot slot = mesh->graph().vertexSlot(vertex);
    clickVertex(key, vertex, shift);
    if (_mode == Mode::Edit) {
        selectionChanged();  // in edit mode every vertex selection is everyone's
    }
    Drag drag;
    drag.mesh = key;
    drag.axisFlags = axisFlags == 0 ? 7u : axisFlags;
    selectedVertices(*mesh, drag.ids, drag.start);
    sendVertexEdit(key, EditReason::Select, drag.ids, drag.start);
    if (mesh->graph().vertexStates()[slot] & kStateSelected) {
        // The drag plane passes through the pressed vertex.
        beginDrag(std::move(drag), view, cursorPx, worldPositionOf(*mesh, slot));
    }
    return true;
}

bool SelectionTool::beginDrag(Drag drag, const PickView& view, glm::vec2 cursorPx,
                              glm::dvec3 through) {
    const auto ray = input::rayThroughPixel(view.clipFromWorld, cursorPx, view.viewportPx);
    if (!ray) {
        return false;
    }
    // The anchor is the cursor's point on the plane; moves are measured from it.
    drag.planeNormal = dragPlaneNormal(drag.axisFlags, view.viewDirection);
    const auto anchor =
        input::intersectPlane(*ray, glm::vec3(through), glm::vec3(drag.planeNormal));
    if (!anchor) {
        return false;
    }
    drag.anchor = glm::dvec3(*anchor);
    drag.current = drag.start;
    _drag = std::move(drag);
    return true;
}

bool SelectionTool::grab(const PickView& view, glm::vec2 cursorPx) {
    release();
    const World& world = _core.world();
    for (const VertexEditorSpec& editor : _core.vertexEditors()) {
        const Mesh* mesh = editor.enabled ? world.mesh(editor.mesh) : nullptr;
        if (!mesh || !mesh->properties().visible) {
            continue;
        }
        Drag drag;
        drag.mesh = editor.mesh;
        drag.axisFlags = editor.axisFlags == 0 ? 7u : editor.axisFlags;
        selectedVertices(*mesh, drag.ids, drag.start);
        if (drag.ids.empty()) {
            continue;
        }
        // The plane passes through the selection's center.
        glm::dvec3 center(0.0);
        for (std::size_t k = 0; k < drag.ids.size(); ++k) {
            center += glm::dvec3(drag.start[3 * k], drag.start[3 * k + 1], drag.start[3 * k + 2]);
        }
        center /= double(drag.ids.size());
        return beginDrag(std::move(drag), view, cursorPx, worldPointOf(*mesh, center));
    }
    return false;
}

bool SelectionTool::cancel() {
    if (!_drag || !_drag->moved) {
        _drag.reset();
        return false;
    }
    if (const CommandResult error =
            _core.world().moveVertices(_drag->mesh, _drag->ids, _drag->start)) {
        _core.logMessage(LogLevel::Error, "cannot move vertices back: " + error->message);
    } else {
        _drag->current = _drag->start;
        sendVertexEdit(_drag->mesh, EditReason::Drag, _drag->ids, _drag->current);
    }
    release();
    return true;
}

bool SelectionTool::drag(const PickView& view, glm::vec2 cursorPx) {
    if (!_drag) {
        return false;
    }
    const Mesh* mesh = _core.world().mesh(_drag->mesh);
    const auto ray = input::rayThroughPixel(view.clipFromWorld, cursorPx, view.viewportPx);
    if (!mesh || !ray) {
        return false;
    }
    const auto point =
        input::intersectPlane(*ray, glm::vec3(_drag->anchor), glm::vec3(_drag->planeNormal));
    if (!point) {
        return false;
    }
    glm::dvec3 delta = glm::dvec3(*point) - _drag->anchor;
    const glm::dvec3 scale = mesh->properties().worldScale;
    for (int axis = 0; axis < 3; ++axis) {
        delta[axis] = (_drag->axisFlags & (1u << axis)) && scale[axis] != 0.0
                          ? delta[axis] / scale[axis]
                          : 0.0;
    }
    std::vector<double> next(_drag->start.size());
    for (std::size_t k = 0; k < _drag->ids.size(); ++k) {
        for (int axis = 0; axis < 3; ++axis) {
            next[3 * k + axis] = _drag->start[3 * k + axis] + delta[axis];
        }
    }
    if (!_drag->moved) {
        _drag->moved = true;
        sendVertexEdit(_drag->mesh, EditReason::BeginDrag, _drag->ids, _drag->start);
    }
    if (const CommandResult error = _core.world().moveVertices(_drag->mesh, _drag->ids, next)) {
        _core.logMessage(LogLevel::Error, "cannot move vertices: " + error->message);
        release();  // the client hears the drag end where the vertices last were
        return false;
    }
    _drag->current = std::move(next);
    sendVertexEdit(_drag->mesh, EditReason::Drag, _drag->ids, _drag->current);
    return true;
}

void SelectionTool::release() {
    if (_drag && _drag->moved) {
        sendVertexEdit(_drag->mesh, EditReason::EndDrag, _drag->ids, _drag->current);
    }
    _drag.reset();
}

void SelectionTool::selectMesh(MeshKey mesh, bool shift) {
    applyMeshClick(mesh, shift);
}

bool SelectionTool::changedSince(std::uint64_t revision) {
    if (_core.world().revision() == revision) {
        return false;
    }
    selectionChanged();
    return true;
}

void SelectionTool::selectionChanged() {
    // Without connected clients there is nobody to tell; the world holds the selection.
    _core.sendEvent(SelectionChangedEvent{});
}

void SelectionTool::sendVertexEdit(MeshKey mesh, EditReason reason,
                                   const std::vector<std::uint32_t>& ids,
                                   const std::vector<double>& positions) {
    VertexEditedEvent event;
    event.mesh = mesh;
    event.reason = reason;
    event.vertexIds = ids;
    event.positions = positions;
    std::string error;
    if (!_core.sendEvent(event, &error)) {
        _core.logMessage(LogLevel::Warning, "vertex edit not delivered: " + error);
    }
}

}  // namespace nb::viewer::tools
