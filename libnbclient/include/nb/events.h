/// \file
/// Events the viewer sends to a session, delivered to handlers by Session::processEvents.
/// \ingroup panels
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nb/element_kind.h"
#include "nb/exact_point3.h"
#include "nb/ids.h"
#include "nb/selection.h"
#include "nb/vec3.h"
#include "nb/widget_value.h"

namespace nb {

/// \addtogroup panels
/// @{

/// The user chose the operator; it is now the active operator.
struct OperatorInvokedEvent {
    /// The operator the user chose.
    OperatorId op{};
};

/// The user popped the operator, or another one became active.
struct OperatorFinishRequestEvent {
    /// The operator asked to finish.
    OperatorId op{};
};

/// A panel widget changed (value) or was clicked (monostate value).
struct WidgetEvent {
    /// The operator whose panel holds the widget.
    OperatorId op{};
    /// The widget, as given in the Panel.
    WidgetId widget{};
    /// The widget's new value; empty (monostate) for a button click.
    WidgetValue value{};
};

/// What the mouse did.
enum class MouseAction : std::uint8_t { Press, Release, Move, Wheel, DoubleClick };
/// The button that was pressed or released (None for moves and the wheel).
enum class MouseButton : std::uint8_t { None, Left, Right, Middle };

/// Bits of `modifiers` in mouse and key events.
enum Modifier : std::uint32_t { kShift = 1, kCtrl = 2, kAlt = 4 };

/// The mouse did something over the render view while this client's operator was active
/// (the left button is the camera's and never reported).
struct MouseEvent {
    /// What happened.
    MouseAction action = MouseAction::Move;
    /// Which button, for presses, releases and double clicks.
    MouseButton button = MouseButton::None;
    /// Modifier bits (kShift, kCtrl, kAlt) held at the time.
    std::uint32_t modifiers = 0;
    double x = 0.0;  ///< pixels from the render view's left edge
    double y = 0.0;  ///< pixels from its top edge
    /// Wheel steps (positive away from the user), for Wheel actions.
    double wheelDelta = 0.0;
    Vec3 rayOrigin{};  ///< world-space pick ray
    /// Direction of the world-space pick ray (unit length).
    Vec3 rayDirection{};
    /// The entity under the cursor, if any.
    std::optional<EntityRef> picked{};
    /// The vertex of `picked` under the cursor, if any.
    std::optional<VertexId> pickedVertex{};
};

/// Whether a key went down or up.
enum class KeyAction : std::uint8_t { Press, Release };

/// A key was pressed or released over the render view while this client's operator was active.
struct KeyEvent {
    /// Press or release.
    KeyAction action = KeyAction::Press;
    std::uint32_t key = 0;  ///< Qt::Key numbering
    /// The text the key produces (UTF-8), empty for keys without text.
    std::string text{};
    /// Modifier bits (kShift, kCtrl, kAlt) held at the time.
    std::uint32_t modifiers = 0;
    /// True for the repeats of a held key.
    bool autoRepeat = false;
};

/// The user's selection changed (any client's entities).
struct SelectionChangedEvent {
    /// The whole new selection.
    Selection selection{};
};

/// Where a vertex editor acts (Session::enableVertexEditor).
enum class VertexEditorScope : std::uint8_t {
    Always,   ///< in object and edit mode; the client keeps the editor's vertex selection
    EditMode  ///< only in edit mode on the selected mesh; selected like any mesh's vertices
};

/// Which part of an edit a VertexEditedEvent reports.
enum class EditReason : std::uint8_t { Select, BeginDrag, Drag, EndDrag };

/// The user edited vertices of a mesh through a vertex editor.
struct VertexEditedEvent {
    /// The edited mesh.
    MeshId mesh{};
    /// The mesh's owner; 0 means this session.
    ClientInstance owner = 0;
    /// Selection, or the start, a step or the end of a drag.
    EditReason reason = EditReason::Select;
    /// The selected or moved vertices.
    std::vector<VertexId> vertices{};
    std::vector<Vec3> positions{};  ///< new positions, one per vertex
    /// EndDrag of a move the user typed (numeric entry): the offset every moved vertex
    /// got, exactly (mesh coordinates); empty for mouse moves.
    std::optional<ExactPoint3> exactOffset{};
};

/// The animations before an animation barrier have all ended.
struct AnimationsDoneEvent {
    /// The barrier that was reached.
    BarrierId barrier{};
};

/// The user's answer at a step checkpoint: go on one step, go on until the next phase,
/// stop pausing (Run), or abort the algorithm.
/// \ingroup stepping
enum class StepMode : std::uint8_t { Step, NextPhase, Run, Abort };

/// The viewer's answer to a step checkpoint (Session::tryStep waits for it).
/// \ingroup stepping
struct StepPermissionEvent {
    /// The checkpoint answered.
    CheckpointId checkpoint{};
    /// The user's answer.
    StepMode mode = StepMode::Step;
};

/// @}

}  // namespace nb
