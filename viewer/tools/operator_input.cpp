#include "viewer/tools/operator_input.h"

#include "viewer/input/picking.h"

#include "viewer/core/viewer_core.h"

namespace nb::viewer::tools {

bool OperatorInput::operatorActive() const {
    return _core.operators().active().has_value();
}

void OperatorInput::send(const ViewerEvent& event) {
    // The only failure left is a client that went away meanwhile; input to it is dropped.
    _core.sendEvent(event);
}

bool OperatorInput::mouse(const PickView& view, MouseEventData event) {
    if (!operatorActive()) {
        _pendingMove.reset();
        return false;
    }
    const glm::vec2 cursor{float(event.x), float(event.y)};
    if (const auto ray = input::rayThroughPixel(view.clipFromWorld, cursor, view.viewportPx)) {
        event.rayOrigin = glm::dvec3(ray->origin);
        event.rayDirection = glm::dvec3(ray->direction);
    }
    if (event.action == MouseAction::Move) {
        const bool wasPending = _pendingMove.has_value();
        _pendingMove = event;
        return !wasPending;
    }
    flushMove();
    if (event.action == MouseAction::Press || event.action == MouseAction::Release ||
        event.action == MouseAction::DoubleClick) {
        // A pick costs a pass over the visible meshes: done for clicks, not for moves.
        if (const auto pick = _picker.pick(_core.world(), view, cursor)) {
            event.picked = EntityKey::mesh(pick->mesh);
            event.pickedVertex = pick->vertex;
        }
    }
    send(event);
    return false;
}

void OperatorInput::flushMove() {
    if (!_pendingMove) {
        return;
    }
    const MouseEventData move = *_pendingMove;
    _pendingMove.reset();
    if (operatorActive()) {
        send(move);
    }
}

void OperatorInput::key(KeyEventData event) {
    if (!operatorActive()) {
        return;
    }
    flushMove();
    send(event);
}

}  // namespace nb::viewer::tools
