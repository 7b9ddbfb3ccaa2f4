#pragma once

#include "viewer/tools/world_picking.h"

#include "viewer/world/viewer_event.h"

#include <optional>

namespace nb::viewer {
class ViewerCore;
}

namespace nb::viewer::tools {

/// Mouse and keys of the render view, forwarded to the active operator's client as
/// Event.mouse and Event.key (nothing is sent while no operator is active).
///
/// The viewer keeps its own controls: what it forwards it also handles (the right button
/// still selects, the wheel still zooms). Left-button presses and releases, and moves
/// with the left button held, belong to the camera and are not forwarded. Every mouse
/// event carries the world-space pick ray through the cursor; presses, releases and
/// double clicks also what is drawn under it (mesh, and vertex when one is picked).
/// Moves are coalesced: the newest is kept back until flushMove() or the next other
/// event, so a fast mouse does not flood the client.
///
/// Knows no Qt: the render view translates its events into these calls.
class OperatorInput {
public:
    /// `picker` is shared with the selection, which looks at the same clicks.
    OperatorInput(ViewerCore& core, WorldPicker& picker) : _core(core), _picker(picker) {}

    /// A mouse event of the render view, with action, button, modifiers, position (device
    /// pixels) and wheel delta set. Returns true when a move was kept back: the caller
    /// calls flushMove() soon (about a frame later).
    bool mouse(const PickView& view, MouseEventData event);
    /// Sends the move kept back, if any.
    void flushMove();
    /// A key the render view did not use itself.
    void key(KeyEventData event);

private:
    bool operatorActive() const;
    void send(const ViewerEvent& event);

    ViewerCore& _core;
    WorldPicker& _picker;
    std::optional<MouseEventData> _pendingMove;
};

}  // namespace nb::viewer::tools
