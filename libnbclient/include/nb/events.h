// Events the viewer sends to a session, delivered to handlers by Session::processEvents.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nb/element_kind.h"
#include "nb/ids.h"
#include "nb/selection.h"
#include "nb/vec3.h"
#include "nb/widget_value.h"

namespace nb {

/// The user chose the operator; it is now the active operator.
struct OperatorInvokedEvent {
    OperatorId op;
};

/// The user popped the operator, or another one became active.
struct OperatorFinishRequestEvent {
    OperatorId op;
};

/// A panel widget changed (value) or was clicked (monostate value).
struct WidgetEvent {
    OperatorId op;
    WidgetId widget;
    WidgetValue value;
};

enum class MouseAction : std::uint8_t { Press, Release, Move, Wheel, DoubleClick };
enum class MouseButton : std::uint8_t { None, Left, Right, Middle };

/// Bits of `modifiers` in mouse and key events.
enum Modifier : std::uint32_t { kShift = 1, kCtrl = 2, kAlt = 4 };

struct MouseEvent {
    MouseAction action = MouseAction::Move;
    MouseButton button = MouseButton::None;
    std::uint32_t modifiers = 0;
    double x = 0.0;  ///< pixels from the render view's left edge
    double y = 0.0;  ///< pixels from its top edge
    double wheelDelta = 0.0;
    Vec3 rayOrigin;  ///< world-space pick ray
    Vec3 rayDirection;
    std::optional<EntityRef> picked;
    std::optional<VertexId> pickedVertex;
};

enum class KeyAction : std::uint8_t { Press, Release };

struct KeyEvent {
    KeyAction action = KeyAction::Press;
    std::uint32_t key = 0;  ///< Qt::Key numbering
    std::string text;
    std::uint32_t modifiers = 0;
    bool autoRepeat = false;
};

struct SelectionChangedEvent {
    Selection selection;
};

enum class EditReason : std::uint8_t { Select, BeginDrag, Drag, EndDrag };

/// The user edited vertices of a mesh through a vertex editor.
struct VertexEditedEvent {
    MeshId mesh;
    ClientInstance owner = 0;
    EditReason reason = EditReason::Select;
    std::vector<VertexId> vertices;
    std::vector<Vec3> positions;  ///< new positions, one per vertex
};

struct AnimationsDoneEvent {
    BarrierId barrier;
};

enum class StepMode : std::uint8_t { Step, NextPhase, Run, Abort };

struct StepPermissionEvent {
    CheckpointId checkpoint;
    StepMode mode = StepMode::Step;
};

}  // namespace nb
