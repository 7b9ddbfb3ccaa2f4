#include "viewer/tools/selection_tool.h"

#include "viewer/input/picking.h"

#include "viewer/core/viewer_core.h"
#include "viewer/world/exact_offset.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <bit>
#include <cmath>

namespace nb::viewer::tools {
namespace {

// The exact texts x, y, z of a vertex slot ("", "", "" when it has none).
void appendExact(const MeshGraph& graph, Slot slot, std::vector<std::string>& out) {
    std::string_view joined = graph.exact(slot);
    for (int axis = 0; axis < 3; ++axis) {
        const std::size_t end = std::min(joined.find('\n'), joined.size());
        out.emplace_back(joined.substr(0, end));
        joined.remove_prefix(std::min(end + 1, joined.size()));
    }
}

// The selected vertices of a mesh, by slot order, with their positions (mesh coordinates)
// and exact texts.
void selectedVertices(const Mesh& mesh, std::vector<std::uint32_t>& ids,
                      std::vector<double>& positions, std::vector<std::string>* exact = nullptr) {
    ids.clear();
    positions.clear();
    const MeshGraph& graph = mesh.graph();
    const auto states = graph.vertexStates();
    const auto all = graph.positions();
    for (Slot s = 0; s < graph.vertexSlotCount(); ++s) {
        if ((states[s] & (kStateAlive | kStateSelected)) == (kStateAlive | kStateSelected)) {
            ids.push_back(graph.vertexIds()[s]);
            positions.insert(positions.end(), all.begin() + 3 * s, all.begin() + 3 * s + 3);
            if (exact) {
                appendExact(graph, s, *exact);
            }
        }
    }
}

// The plane an axis-constrained move runs in: it holds the axis and faces the view as
// much as such a plane can; nothing when the axis points along the view.
std::optional<glm::dvec3> axisPlaneNormal(int axis, const glm::vec3& viewDirection) {
    glm::dvec3 along(0.0);
    along[axis] = 1.0;
    const glm::dvec3 view(viewDirection);
    const glm::dvec3 normal = view - glm::dot(view, along) * along;
    if (glm::length(normal) < 1e-3) {
        return std::nullopt;
    }
    return glm::normalize(normal);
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
        // Edit-mode-only editors act through edit mode's clicks below.
        const Mesh* mesh =
            editor.enabled && !editor.editModeOnly ? world.mesh(editor.mesh) : nullptr;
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
    const bool changed = changedSince(before);
    // A press on a selected vertex of a mesh whose editor drags it starts a drag.
    if (hit && !shift) {
        if (const VertexEditorSpec* editor = dragEditor(hit->first)) {
            const Mesh& mesh = *world.mesh(hit->first);
            const Slot slot = mesh.graph().vertexSlot(hit->second);
            Drag drag;
            drag.mesh = hit->first;
            drag.axisFlags = editor->axisFlags == 0 ? 7u : editor->axisFlags;
            selectedVertices(mesh, drag.ids, drag.start, &drag.startExact);
            beginDrag(std::move(drag), view, cursorPx, worldPositionOf(mesh, slot));
        }
    }
    return changed;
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
        return editor.enabled && !editor.editModeOnly && editor.mesh == mesh;
    });
}

const VertexEditorSpec* SelectionTool::dragEditor(MeshKey mesh) const {
    for (const VertexEditorSpec& editor : _core.vertexEditors()) {
        if (editor.enabled && editor.mesh == mesh &&
            (!editor.editModeOnly ||
             (_mode == Mode::Edit && _core.world().isSelected(EntityKey::mesh(mesh))))) {
            return &editor;
        }
    }
    return nullptr;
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
    selectedVertices(*mesh, drag.ids, drag.start, &drag.startExact);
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
    drag.cursorPx = cursorPx;
    drag.startCursorPx = cursorPx;
    drag.towardViewer = -glm::normalize(glm::dvec3(view.viewDirection));
    drag.current = drag.start;
    drag.kind = _moveKind;
    if (const Mesh* mesh = _core.world().mesh(drag.mesh); mesh && !drag.ids.empty()) {
        for (std::size_t k = 0; k < drag.ids.size(); ++k) {
            drag.centerLocal +=
                glm::dvec3(drag.start[3 * k], drag.start[3 * k + 1], drag.start[3 * k + 2]);
        }
        drag.centerLocal /= double(drag.ids.size());
        drag.centerWorld = worldPointOf(*mesh, drag.centerLocal);
        drag.anchorDistance = glm::length(drag.anchor - drag.centerWorld);
    }
    _drag = std::move(drag);
    return true;
}

bool SelectionTool::grab(const PickView& view, glm::vec2 cursorPx) {
    release();
    glm::dvec3 centerWorld(0.0);
    auto drag = grabbable(&centerWorld);
    // The plane passes through the selection's center.
    return drag && beginDrag(std::move(*drag), view, cursorPx, centerWorld);
}

std::optional<glm::dvec3> SelectionTool::grabCenterWorld() const {
    glm::dvec3 centerWorld(0.0);
    if (!grabbable(&centerWorld)) {
        return std::nullopt;
    }
    return centerWorld;
}

std::optional<SelectionTool::Drag> SelectionTool::grabbable(glm::dvec3* centerWorld) const {
    const World& world = _core.world();
    for (const VertexEditorSpec& editor : _core.vertexEditors()) {
        const Mesh* mesh = dragEditor(editor.mesh) == &editor ? world.mesh(editor.mesh) : nullptr;
        if (!mesh || !mesh->properties().visible) {
            continue;
        }
        Drag drag;
        drag.mesh = editor.mesh;
        drag.axisFlags = editor.axisFlags == 0 ? 7u : editor.axisFlags;
        selectedVertices(*mesh, drag.ids, drag.start, &drag.startExact);
        if (drag.ids.empty()) {
            continue;
        }
        glm::dvec3 center(0.0);
        for (std::size_t k = 0; k < drag.ids.size(); ++k) {
            center += glm::dvec3(drag.start[3 * k], drag.start[3 * k + 1], drag.start[3 * k + 2]);
        }
        *centerWorld = worldPointOf(*mesh, center / double(drag.ids.size()));
        return drag;
    }
    return std::nullopt;
}

std::optional<std::array<std::string, 3>> SelectionTool::grabCenterText() const {
    glm::dvec3 centerWorld(0.0);
    auto drag = grabbable(&centerWorld);
    const Mesh* mesh = drag ? _core.world().mesh(drag->mesh) : nullptr;
    if (!mesh) {
        return std::nullopt;
    }
    const std::size_t n = drag->ids.size();
    std::array<std::string, 3> texts;
    for (std::size_t axis = 0; axis < 3; ++axis) {
        ExactOffset sum = ExactOffset::fromDouble(0.0);
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = 3 * k + axis;
            const auto c = ExactOffset::ofCoordinate(drag->startExact[i], drag->start[i]);
            if (!c) {
                return std::nullopt;
            }
            sum = sum.plus(*c);
        }
        const auto center = sum.dividedBy(double(n));
        if (!center) {
            return std::nullopt;
        }
        const MeshProperties& p = mesh->properties();
        texts[axis] = center->times(ExactOffset::fromDouble(p.worldScale[int(axis)]))
                          .plus(ExactOffset::fromDouble(p.worldPosition[int(axis)]))
                          .text();
    }
    return texts;
}

bool SelectionTool::placeCenter(int axis, const ExactOffset& worldValue, std::string* why) {
    auto fail = [why](std::string reason) {
        if (why != nullptr) {
            *why = std::move(reason);
        }
        return false;
    };
    if (axis < 0 || axis > 2) {
        return fail("no such axis");
    }
    release();
    glm::dvec3 centerWorld(0.0);
    auto drag = grabbable(&centerWorld);
    const Mesh* mesh = drag ? _core.world().mesh(drag->mesh) : nullptr;
    if (!mesh) {
        return fail("no vertices are selected that can be moved");
    }
    if (!(drag->axisFlags & (1u << axis))) {
        return fail("the mesh's vertex editor does not move along this axis");
    }
    const MeshProperties& p = mesh->properties();
    // The target in mesh coordinates, and the centre there, exactly.
    const auto target = worldValue.minus(ExactOffset::fromDouble(p.worldPosition[axis]))
                            .dividedBy(p.worldScale[axis]);
    _drag = std::move(*drag);
    _drag->current = _drag->start;
    _drag->kind = MoveKind::Translate;
    _drag->axis = axis;
    const auto coordinates = exactStartAndCentre();
    if (!target || !coordinates) {
        _drag.reset();
        return fail("the selection's coordinates are not exact numbers");
    }
    const std::size_t n = _drag->ids.size();
    const ExactOffset offset = target->minus((*coordinates)[3 * n + std::size_t(axis)]);
    std::vector<double> next = _drag->start;
    std::vector<std::string> exact(3 * n);
    for (std::size_t i = 0; i < 3 * n; ++i) {
        // Every coordinate gets its exact text, the moved ones their new value.
        const ExactOffset value =
            i % 3 == std::size_t(axis) ? (*coordinates)[i].plus(offset) : (*coordinates)[i];
        exact[i] = value.text();
        next[i] = value.toDouble();
    }
    _drag->exactOffset.assign(3, ExactOffset::fromDouble(0.0).text());
    _drag->exactOffset[std::size_t(axis)] = offset.text();
    _drag->typed = worldValue.text();  // the end of the drag carries the exact offset
    if (!moveTo(std::move(next), exact)) {
        return fail("the world refused the move");
    }
    release();
    return true;
}

bool SelectionTool::cancel() {
    if (!_drag || !_drag->moved) {
        _drag.reset();
        return false;
    }
    if (const CommandResult error = _core.world().moveVertices(
            _drag->mesh, _drag->ids, _drag->start,
            std::vector<std::string_view>(_drag->startExact.begin(), _drag->startExact.end()))) {
        _core.logMessage(LogLevel::Error, "cannot move vertices back: " + error->message);
    } else {
        _drag->current = _drag->start;
        sendVertexEdit(_drag->mesh, EditReason::Drag, _drag->ids, _drag->current);
    }
    release();
    return true;
}

bool SelectionTool::drag(const PickView& view, glm::vec2 cursorPx, bool snap) {
    if (!_drag) {
        return false;
    }
    _drag->cursorPx = cursorPx;
    if (!_drag->typed.empty()) {
        return false;  // a typed move holds until its text is erased
    }
    if (_drag->kind == MoveKind::Rotate) {
        const auto center = input::projectToPixel(view.clipFromWorld, glm::vec3(_drag->centerWorld),
                                                  view.viewportPx);
        if (!center) {
            return false;
        }
        const glm::vec2 from = _drag->startCursorPx - glm::vec2(*center);
        const glm::vec2 to = cursorPx - glm::vec2(*center);
        if (glm::length(from) < 1.0f || glm::length(to) < 1.0f) {
            return false;  // on the centre the angle means nothing
        }
        // Counter-clockwise on screen (pixel rows grow downwards) turns positively about
        // the axis toward the viewer; an axis pointing away turns the other way round.
        double degrees =
            -glm::degrees(double(std::atan2(to.y, to.x)) - double(std::atan2(from.y, from.x)));
        const glm::dvec3 axis = rotationAxis();
        if (glm::dot(axis, _drag->towardViewer) < 0.0) {
            degrees = -degrees;
        }
        if (snap) {
            degrees = std::round(degrees / kSnapDegrees) * kSnapDegrees;
        }
        return rotateBy(degrees, axis);
    }
    const auto ray = input::rayThroughPixel(view.clipFromWorld, cursorPx, view.viewportPx);
    if (!ray) {
        return false;
    }
    const auto point =
        input::intersectPlane(*ray, glm::vec3(_drag->anchor), glm::vec3(_drag->planeNormal));
    if (!point) {
        return false;
    }
    if (_drag->kind == MoveKind::Scale) {
        double factor =
            _drag->anchorDistance > 1e-12
                ? glm::length(glm::dvec3(*point) - _drag->centerWorld) / _drag->anchorDistance
                : 1.0;
        if (snap) {
            factor = std::round(factor / kSnapStep) * kSnapStep;
        }
        return scaleBy(factor);
    }
    glm::dvec3 delta = glm::dvec3(*point) - _drag->anchor;
    if (_drag->axis >= 0) {
        const double along = delta[_drag->axis];
        delta = glm::dvec3(0.0);
        delta[_drag->axis] = along;
    }
    if (snap) {
        delta = glm::round(delta / kSnapStep) * kSnapStep;
    }
    return moveBy(delta);
}

bool SelectionTool::moveBy(glm::dvec3 worldDelta) {
    const Mesh* mesh = _core.world().mesh(_drag->mesh);
    if (!mesh) {
        return false;
    }
    const glm::dvec3 scale = mesh->properties().worldScale;
    for (int axis = 0; axis < 3; ++axis) {
        worldDelta[axis] = (_drag->axisFlags & (1u << axis)) && scale[axis] != 0.0
                               ? worldDelta[axis] / scale[axis]
                               : 0.0;
    }
    std::vector<double> next(_drag->start.size());
    for (std::size_t k = 0; k < _drag->ids.size(); ++k) {
        for (int axis = 0; axis < 3; ++axis) {
            next[3 * k + axis] = _drag->start[3 * k + axis] + worldDelta[axis];
        }
    }
    return moveTo(std::move(next), {});
}

bool SelectionTool::scales(int axis) const {
    return (_drag->axisFlags & (1u << axis)) && (_drag->axis < 0 || _drag->axis == axis);
}

bool SelectionTool::scaleBy(double factor) {
    std::vector<double> next = _drag->start;
    for (std::size_t k = 0; k < _drag->ids.size(); ++k) {
        for (int axis = 0; axis < 3; ++axis) {
            if (scales(axis)) {
                const double c = _drag->centerLocal[axis];
                next[3 * k + axis] = c + (_drag->start[3 * k + axis] - c) * factor;
            }
        }
    }
    return moveTo(std::move(next), {});
}

std::optional<std::vector<ExactOffset>> SelectionTool::exactStartAndCentre() const {
    const std::size_t n = _drag->ids.size();
    if (n == 0) {
        return std::nullopt;
    }
    std::vector<ExactOffset> coordinates;
    coordinates.reserve(3 * n + 3);
    for (std::size_t i = 0; i < 3 * n; ++i) {
        const auto c = ExactOffset::ofCoordinate(_drag->startExact[i], _drag->start[i]);
        if (!c) {
            return std::nullopt;
        }
        coordinates.push_back(*c);
    }
    // The centre exactly: the mean of the exact start coordinates.
    for (std::size_t axis = 0; axis < 3; ++axis) {
        ExactOffset sum = ExactOffset::fromDouble(0.0);
        for (std::size_t k = 0; k < n; ++k) {
            sum = sum.plus(coordinates[3 * k + axis]);
        }
        const auto center = sum.dividedBy(double(n));
        if (!center) {
            return std::nullopt;
        }
        coordinates.push_back(*center);
    }
    return coordinates;
}

bool SelectionTool::applyTypedScale(const ExactOffset& factor) {
    const auto coordinates = exactStartAndCentre();
    if (!coordinates) {
        return false;
    }
    const std::size_t n = _drag->ids.size();
    std::vector<double> next = _drag->start;
    std::vector<std::string> exact(3 * n);
    for (std::size_t axis = 0; axis < 3; ++axis) {
        const ExactOffset& center = (*coordinates)[3 * n + axis];
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = 3 * k + axis;
            const ExactOffset& c = (*coordinates)[i];
            const ExactOffset scaled =
                scales(int(axis)) ? center.plus(c.minus(center).times(factor)) : c;
            exact[i] = scaled.text();
            next[i] = scaled.toDouble();
        }
    }
    _drag->exactOffset.clear();  // only translations carry an offset
    return moveTo(std::move(next), exact);
}

glm::dvec3 SelectionTool::rotationAxis() const {
    glm::dvec3 axis(0.0);
    if (_drag->axis >= 0) {
        axis[_drag->axis] = 1.0;
    } else if (std::popcount(_drag->axisFlags & 7u) == 2) {
        axis[std::countr_zero(~_drag->axisFlags & 7u)] = 1.0;
    } else {
        axis = _drag->towardViewer;
    }
    return axis;
}

bool SelectionTool::rotateBy(double degrees, glm::dvec3 axisWorld) {
    const Mesh* mesh = _core.world().mesh(_drag->mesh);
    if (!mesh) {
        return false;
    }
    // Turned in world space (the mesh's scale applied), then back to mesh coordinates.
    const glm::dvec3 scale = mesh->properties().worldScale;
    const glm::dvec3 u = glm::normalize(axisWorld);
    const double radians = glm::radians(degrees);
    const double c = std::cos(radians);
    const double s = std::sin(radians);
    std::vector<double> next = _drag->start;
    for (std::size_t k = 0; k < _drag->ids.size(); ++k) {
        const glm::dvec3 p(_drag->start[3 * k], _drag->start[3 * k + 1], _drag->start[3 * k + 2]);
        const glm::dvec3 d = (p - _drag->centerLocal) * scale;
        // Rodrigues' rotation formula.
        const glm::dvec3 turned = d * c + glm::cross(u, d) * s + u * glm::dot(u, d) * (1.0 - c);
        for (int axis = 0; axis < 3; ++axis) {
            if ((_drag->axisFlags & (1u << axis)) && scale[axis] != 0.0) {
                next[3 * k + std::size_t(axis)] =
                    _drag->centerLocal[axis] + turned[axis] / scale[axis];
            }
        }
    }
    _drag->exactOffset.clear();  // a rotation is no offset
    return moveTo(std::move(next), {});
}

bool SelectionTool::applyTypedRotation(double degrees) {
    const int axis = _drag->axis >= 0 ? _drag->axis : 2;
    const std::size_t a = std::size_t((axis + 1) % 3);  // turned into b by a quarter turn
    const std::size_t b = std::size_t((axis + 2) % 3);
    if (!(_drag->axisFlags & (1u << a)) || !(_drag->axisFlags & (1u << b))) {
        return false;  // the editor may not change a coordinate the turn changes
    }
    glm::dvec3 axisWorld(0.0);
    axisWorld[axis] = 1.0;
    const double quarters = degrees / 90.0;
    const Mesh* mesh = _core.world().mesh(_drag->mesh);
    const auto coordinates = exactStartAndCentre();
    if (!mesh || quarters != std::round(quarters) || !coordinates ||
        mesh->properties().worldScale[a] != mesh->properties().worldScale[b]) {
        return rotateBy(degrees, axisWorld);
    }
    // A quarter turn maps (a, b) to (-b, a) about the centre: exact.
    const int turns = ((int(std::fmod(quarters, 4.0)) % 4) + 4) % 4;
    const std::size_t n = _drag->ids.size();
    const ExactOffset zero = ExactOffset::fromDouble(0.0);
    std::vector<double> next = _drag->start;
    std::vector<std::string> exact(3 * n);
    for (std::size_t k = 0; k < n; ++k) {
        const ExactOffset& ca = (*coordinates)[3 * n + a];
        const ExactOffset& cb = (*coordinates)[3 * n + b];
        ExactOffset da = (*coordinates)[3 * k + a].minus(ca);
        ExactOffset db = (*coordinates)[3 * k + b].minus(cb);
        for (int t = 0; t < turns; ++t) {
            ExactOffset turnedA = zero.minus(db);
            db = da;
            da = turnedA;
        }
        for (std::size_t i = 0; i < 3; ++i) {
            const ExactOffset& value = i == a   ? ca.plus(da)
                                       : i == b ? cb.plus(db)
                                                : (*coordinates)[3 * k + i];
            exact[3 * k + i] = value.text();
            next[3 * k + i] = value.toDouble();
        }
    }
    _drag->exactOffset.clear();
    return moveTo(std::move(next), exact);
}

bool SelectionTool::moveTo(std::vector<double> next, const std::vector<std::string>& exact) {
    if (!_drag->moved) {
        _drag->moved = true;
        sendVertexEdit(_drag->mesh, EditReason::BeginDrag, _drag->ids, _drag->start);
    }
    if (const CommandResult error =
            _core.world().moveVertices(_drag->mesh, _drag->ids, next,
                                       std::vector<std::string_view>(exact.begin(), exact.end()))) {
        _core.logMessage(LogLevel::Error, "cannot move vertices: " + error->message);
        release();  // the client hears the drag end where the vertices last were
        return false;
    }
    _drag->current = std::move(next);
    sendVertexEdit(_drag->mesh, EditReason::Drag, _drag->ids, _drag->current);
    return true;
}

bool SelectionTool::constrainToAxis(const PickView& view, int axis) {
    if (!_drag || axis < 0 || axis > 2) {
        return false;
    }
    _drag->axis = _drag->axis == axis ? -1 : axis;
    const auto normal =
        _drag->axis >= 0 ? axisPlaneNormal(_drag->axis, view.viewDirection) : std::nullopt;
    _drag->planeNormal = normal ? *normal : dragPlaneNormal(_drag->axisFlags, view.viewDirection);
    if (!_drag->typed.empty()) {
        return applyTyped();
    }
    return drag(view, _drag->cursorPx);
}

bool SelectionTool::typeCharacter(char character) {
    if (!_drag) {
        return false;
    }
    if (character == '\b') {
        if (_drag->typed.empty()) {
            return false;
        }
        _drag->typed.pop_back();
    } else if ((character >= '0' && character <= '9') || character == '.' || character == '-') {
        _drag->typed.push_back(character);
    } else {
        return false;
    }
    if (_drag->typed.empty()) {
        _drag->exactOffset.clear();
        return moveTo(_drag->start, _drag->startExact);
    }
    return applyTyped();
}

bool SelectionTool::applyTyped() {
    const auto typed = ExactOffset::fromDecimal(_drag->typed);
    if (typed && _drag->kind == MoveKind::Scale) {
        return applyTypedScale(*typed);
    }
    if (typed && _drag->kind == MoveKind::Rotate) {
        return applyTypedRotation(typed->toDouble());
    }
    const Mesh* mesh = _core.world().mesh(_drag->mesh);
    const int axis = _drag->axis >= 0 ? _drag->axis : 0;
    if (!typed || !mesh || !(_drag->axisFlags & (1u << axis))) {
        return false;  // e.g. "-" alone, not a number yet
    }
    // World units to mesh coordinates, exactly.
    const auto local = typed->dividedBy(mesh->properties().worldScale[axis]);
    if (!local) {
        return false;
    }
    std::vector<double> next = _drag->start;
    std::vector<std::string> exact = _drag->startExact;
    const ExactOffset zero = ExactOffset::fromDouble(0.0);
    for (std::size_t k = 0; k < _drag->ids.size(); ++k) {
        for (int c = 0; c < 3; ++c) {
            const std::size_t i = 3 * k + std::size_t(c);
            const auto moved = (c == axis ? *local : zero).addedTo(exact[i], next[i]);
            if (!moved) {
                return false;
            }
            exact[i] = moved->text();
            next[i] = moved->toDouble();
        }
    }
    _drag->exactOffset.assign(3, zero.text());
    _drag->exactOffset[std::size_t(axis)] = local->text();
    return moveTo(std::move(next), exact);
}

void SelectionTool::release() {
    if (_drag && _drag->moved) {
        sendVertexEdit(_drag->mesh, EditReason::EndDrag, _drag->ids, _drag->current,
                       _drag->typed.empty() ? std::vector<std::string>() : _drag->exactOffset);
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
                                   const std::vector<double>& positions,
                                   const std::vector<std::string>& exactOffset) {
    VertexEditedEvent event;
    event.mesh = mesh;
    event.reason = reason;
    event.vertexIds = ids;
    event.positions = positions;
    event.exactOffset = exactOffset;
    std::string error;
    if (!_core.sendEvent(event, &error)) {
        _core.logMessage(LogLevel::Warning, "vertex edit not delivered: " + error);
    }
}

}  // namespace nb::viewer::tools
