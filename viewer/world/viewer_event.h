#pragma once
// Events the viewer sends to clients (viewer-side types; the net layer encodes them).
// ViewerCore::sendEvent() routes each kind to the right session (see its comment).

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "viewer/world/operator_registry.h"
#include "viewer/world/panel_spec.h"
#include "viewer/world/world.h"
#include "viewer/world/world_types.h"

namespace nb::viewer {

struct OperatorInvokedEvent {
    OperatorKey op;
};

struct OperatorFinishRequestEvent {
    OperatorKey op;
};

struct WidgetEventData {
    OperatorKey op;
    std::uint32_t widget = 0;
    WidgetValue value;  // monostate for a button click
};

enum class MouseAction : std::uint8_t {
    Press = 1,
    Release = 2,
    Move = 3,
    Wheel = 4,
    DoubleClick = 5
};
enum class MouseButton : std::uint8_t { None = 0, Left = 1, Right = 2, Middle = 3 };
enum ModifierBits : std::uint32_t { kModifierShift = 1, kModifierCtrl = 2, kModifierAlt = 4 };

struct MouseEventData {
    MouseAction action = MouseAction::Move;
    MouseButton button = MouseButton::None;
    std::uint32_t modifiers = 0;
    double x = 0, y = 0;  // pixels from the render view's top-left corner
    double wheelDelta = 0;
    glm::dvec3 rayOrigin{0.0};
    glm::dvec3 rayDirection{0.0, 0.0, -1.0};
    std::optional<EntityKey> picked;
    std::optional<VertexId> pickedVertex;
};

enum class KeyAction : std::uint8_t { Press = 1, Release = 2 };

struct KeyEventData {
    KeyAction action = KeyAction::Press;
    std::uint32_t key = 0;  // Qt::Key numbering
    std::string text;
    std::uint32_t modifiers = 0;
    bool autoRepeat = false;
};

// The world's current selection is sent to every client.
struct SelectionChangedEvent {};

enum class EditReason : std::uint8_t { Select = 1, BeginDrag = 2, Drag = 3, EndDrag = 4 };

struct VertexEditedEvent {
    MeshKey mesh;
    EditReason reason = EditReason::Select;
    std::vector<std::uint32_t> vertexIds;
    std::vector<double> positions;  // x, y, z per id
    // EndDrag of a typed move: the offset x, y, z as exact rationals; empty otherwise.
    std::vector<std::string> exactOffset;
};

struct AnimationsDoneEvent {
    SessionId session;
    std::uint32_t barrier = 0;
};

enum class StepMode : std::uint8_t { Step = 1, NextPhase = 2, Run = 3, Abort = 4 };

struct StepPermissionEvent {
    SessionId session;
    std::uint32_t checkpoint = 0;
    StepMode mode = StepMode::Step;
};

using ViewerEvent = std::variant<OperatorInvokedEvent, OperatorFinishRequestEvent, WidgetEventData,
                                 MouseEventData, KeyEventData, SelectionChangedEvent,
                                 VertexEditedEvent, AnimationsDoneEvent, StepPermissionEvent>;

}  // namespace nb::viewer
