#pragma once

#include "viewer/tools/world_picking.h"

#include "viewer/world/animation_spec.h"
#include "viewer/world/viewer_event.h"
#include "viewer/world/world.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nb::viewer {
class ExactOffset;
class ViewerCore;
}  // namespace nb::viewer

namespace nb::viewer::tools {

/// The right mouse button in the render view, and clicks in the outliner: selection and
/// the vertex editor.
///
/// - A right click on a mesh selects it alone; Shift + right click adds it to the
///   selection or removes it again; a right click on empty space clears the selection.
///   Every change is sent to the clients as Event.selection_changed, and operators act on
///   what is selected.
/// - On a mesh with a client's vertex editor, a right click on a vertex selects that
///   vertex instead (Shift adds or removes it; the editor's vertices are found even behind
///   other meshes) and reports Event.vertex_edited (Select) to
///   the editor's client. Dragging with the right button held, starting on a selected
///   vertex, moves the editor's selected vertices in the view plane (restricted to the
///   editor's axes): the world follows at once, and the client gets BeginDrag, Drag for
///   each move, and EndDrag, with the vertices' new positions in mesh coordinates.
///   G grabs the selected vertices the same way without a button held (the 2015 tool's
///   grab): a left click or Enter keeps them, a right click or Escape puts them back.
///
/// While a drag or grab runs, X, Y or Z constrains the move to that world axis (again:
/// free), Ctrl snaps the move to steps of kSnapStep world units, and typing a number
/// (digits, '.', '-', Backspace) moves the vertices by exactly that much along the chosen
/// axis (x when none is chosen), Blender style: G, Y, 1, Enter moves them by +1 in y. A
/// typed move is exact: the world gets start + the typed decimal as rationals, and the
/// client's EndDrag carries the offset exactly.
///
/// An editor enabled for edit mode only (VertexEditorSpec::editModeOnly, the operator
/// host's meshes) acts as any mesh's vertices in edit mode (selected among the selected
/// meshes, cleared with the mode) and in addition drags and grabs; in object mode a right
/// click on it selects the mesh.
///
/// Edit mode (Tab in the window, the 2015 tool's object/edit mode): a right click selects
/// the vertex of a selected mesh under the cursor instead of a mesh (Shift adds or removes
/// it; a click on no such vertex clears the vertex selection, Shift + click keeps it), for
/// any client's mesh. Every change is sent as Event.selection_changed, whose vertices keep
/// the order of selection. Vertices of meshes without a vertex editor are only selected,
/// never dragged: their client owns the graph. Leaving edit mode clears the vertex
/// selection of the meshes without an editor (an editor's selection is its own).
///
/// Knows no Qt: the render view and the outliner translate their events into these calls.
class SelectionTool {
public:
    enum class Mode { Object, Edit };
    /// What drags, grabs and the gizmo's handles do to the vertices: move them, scale them
    /// about their centre, or rotate them about it (the window's keys 1, 2 and 3; the
    /// thesis' gizmo had the first two). A scale follows the cursor's distance from the
    /// centre, constrained to the chosen axis (none: all axes); a typed number is the
    /// factor, applied exactly. A rotation follows the cursor's angle around the centre on
    /// screen, about the chosen axis (none: the axis toward the viewer, or for an editor of
    /// two axes the third one); a typed number is the angle in degrees about the chosen
    /// axis (none: z), exact for multiples of 90 degrees when the mesh's scale is the same
    /// on both turned axes.
    enum class MoveKind { Translate, Scale, Rotate };

    /// `picker` is shared with the other tools that look at the same clicks.
    SelectionTool(ViewerCore& core, WorldPicker& picker) : _core(core), _picker(picker) {}

    /// A right button press at `cursorPx`. Returns true when the world's selection changed.
    bool press(const PickView& view, glm::vec2 cursorPx, bool shift);
    /// Ctrl's snapping step of a drag, in world units.
    static constexpr double kSnapStep = 0.1;
    /// Ctrl's snapping step of a rotation, in degrees.
    static constexpr double kSnapDegrees = 15.0;

    /// The cursor moved with the right button held (or during a grab). `snap` (Ctrl)
    /// rounds the move to kSnapStep. Returns true when vertices moved.
    bool drag(const PickView& view, glm::vec2 cursorPx, bool snap = false);
    /// During a drag or grab: constrains it to world axis 0 (x), 1 (y) or 2 (z), or frees
    /// it when it was constrained to that axis already. Returns true when vertices moved.
    bool constrainToAxis(const PickView& view, int axis);
    /// During a drag or grab: a character of a typed move ('0'-'9', '.', '-'; '\b' erases
    /// the last one). While the text is a number the vertices sit at start + that number
    /// along the axis. Returns true when vertices moved; false when nothing is dragged or
    /// the character is none of those.
    bool typeCharacter(char character);
    /// The typed text of the running drag (empty when none), and its axis (-1: none).
    std::string typedText() const { return _drag ? _drag->typed : std::string(); }
    int constrainedAxis() const { return _drag ? _drag->axis : -1; }
    /// The right button was released (or a grab confirmed): ends a drag where it is.
    void release();
    /// G: grabs the selected vertices of the first mesh with a vertex editor that has
    /// any, anchored at the cursor; drag() then moves them with the cursor (no button
    /// held), release() keeps them where they are and cancel() puts them back. Returns
    /// false when nothing is selected to grab.
    bool grab(const PickView& view, glm::vec2 cursorPx);
    /// The world centre of what grab() would move now (where the transform gizmo shows),
    /// or nothing when it would move nothing.
    std::optional<glm::dvec3> grabCenterWorld() const;
    /// The exact world coordinates ("p" or "p/q") of that centre: the mean of the exact
    /// positions of what grab() would move, the mesh's scale and offset applied; nothing
    /// when it would move nothing or a coordinate is not exact.
    std::optional<std::array<std::string, 3>> grabCenterText() const;
    /// Numeric entry (the Inspector's fields): moves what grab() would move along world
    /// axis `axis` so that its centre lands exactly on `worldValue`. The client hears a
    /// whole drag (BeginDrag, Drag, EndDrag with the exact offset). False, with the reason
    /// in `*why`, when nothing can be moved so.
    bool placeCenter(int axis, const ExactOffset& worldValue, std::string* why = nullptr);
    /// Ends a drag or grab with the vertices back at their start (the client hears a
    /// Drag and an EndDrag there). Returns true when vertices moved back.
    bool cancel();
    /// A click on a mesh in the outliner: selects it alone, or with Shift toggles it.
    void selectMesh(MeshKey mesh, bool shift);
    /// Select All (A): in object mode every mesh, in edit mode every vertex of the
    /// selected meshes. Returns true (and tells the clients) when the selection changed.
    bool selectAll();
    /// Select None (Alt+A): in object mode no mesh, in edit mode no vertex of the selected
    /// meshes (they stay selected). Returns true when the selection changed.
    bool selectNone();

    /// Switches between object and edit mode (see above). Returns true when the world's
    /// selection changed.
    bool setMode(Mode mode);
    Mode mode() const { return _mode; }
    /// For the next drag or grab (a running one keeps its kind).
    void setMoveKind(MoveKind kind) { _moveKind = kind; }
    MoveKind moveKind() const { return _moveKind; }

    /// Whether a vertex drag is in progress (the button is held after a vertex press).
    bool dragging() const { return _drag && _drag->moved; }
    /// Whether a drag or grab is started (moved or not yet).
    bool hasDrag() const { return _drag.has_value(); }

private:
    struct Drag {
        MeshKey mesh;
        std::uint32_t axisFlags = 0;
        glm::dvec3 anchor{0.0};  // world point under the cursor at the press
        glm::dvec3 planeNormal{0.0, 0.0, 1.0};
        std::vector<std::uint32_t> ids;
        std::vector<double> start;            // mesh coordinates at the press, xyz per id
        std::vector<std::string> startExact;  // their exact texts, xyz per id ("" = none)
        std::vector<double> current;
        bool moved = false;
        int axis = -1;                         // the world axis the move is constrained to, -1 none
        glm::vec2 cursorPx{};                  // the cursor's last position
        std::string typed;                     // a typed move's text
        std::vector<std::string> exactOffset;  // of a typed move that was applied
        MoveKind kind = MoveKind::Translate;
        glm::dvec3 centerLocal{0.0};  // the start positions' centre, mesh coordinates
        glm::dvec3 centerWorld{0.0};
        double anchorDistance = 0.0;             // the anchor's distance from the centre (world)
        glm::vec2 startCursorPx{};               // where the drag began on screen
        glm::dvec3 towardViewer{0.0, 0.0, 1.0};  // the view's backward axis at the start
    };

    // Selects `mesh` alone (Shift: toggles it); no mesh clears unless Shift. Tells the
    // clients and returns true when the selection changed.
    bool applyMeshClick(std::optional<MeshKey> mesh, bool shift);
    bool pressVertex(const PickView& view, glm::vec2 cursorPx, MeshKey mesh, VertexId vertex,
                     bool shift, std::uint32_t axisFlags);
    // Edit mode: a vertex of a selected mesh under the cursor, else clears (not with Shift).
    bool pressInEditMode(const PickView& view, glm::vec2 cursorPx, bool shift);
    // Selects `vertex` alone in its mesh, or with Shift toggles it.
    void clickVertex(MeshKey mesh, VertexId vertex, bool shift);
    // A vertex editor whose client keeps its vertex selection (not an edit-mode-only one).
    bool hasVertexEditor(MeshKey mesh) const;
    // The editor that may drag the mesh's vertices in the current mode, or none.
    const VertexEditorSpec* dragEditor(MeshKey mesh) const;
    // Moves the dragged vertices to start + `worldDelta` (world units; only the editor's
    // axes). False when the world refused (the drag then ended).
    bool moveBy(glm::dvec3 worldDelta);
    // Scales the dragged vertices about their centre by `factor` (see MoveKind).
    bool scaleBy(double factor);
    // Whether a scale changes coordinate `axis` (the editor's axes, the chosen one).
    bool scales(int axis) const;
    bool applyTypedScale(const ExactOffset& factor);
    // The axis a rotation turns about (world, unit): the chosen one, else the third axis of
    // a two-axis editor, else the one toward the viewer.
    glm::dvec3 rotationAxis() const;
    // Rotates the dragged vertices about their centre by `degrees` about `axisWorld`.
    bool rotateBy(double degrees, glm::dvec3 axisWorld);
    // A typed rotation: exact for quarter turns about a world axis, else rotateBy.
    bool applyTypedRotation(double degrees);
    // The exact start coordinates (xyz per id) followed by their centre's three; nothing
    // when one cannot be read exactly.
    std::optional<std::vector<ExactOffset>> exactStartAndCentre() const;
    // Moves the dragged vertices to `next` (mesh coordinates, xyz per id), with exact
    // texts when `exact` is not empty; tells the client (BeginDrag first).
    bool moveTo(std::vector<double> next, const std::vector<std::string>& exact);
    // What grab() would move, with its world centre in `centerWorld`.
    std::optional<Drag> grabbable(glm::dvec3* centerWorld) const;
    // Applies the typed text as a move; false when it is not a number (yet).
    bool applyTyped();
    // Starts a drag of `drag.ids` (positions in `drag.start`) in the plane through
    // `through` (world space) under the cursor. False when the cursor's ray misses it.
    bool beginDrag(Drag drag, const PickView& view, glm::vec2 cursorPx, glm::dvec3 through);
    void selectionChanged();
    // Tells the clients (and returns true) when the world changed since `revision`.
    bool changedSince(std::uint64_t revision);
    void sendVertexEdit(MeshKey mesh, EditReason reason, const std::vector<std::uint32_t>& ids,
                        const std::vector<double>& positions,
                        const std::vector<std::string>& exactOffset = {});

    ViewerCore& _core;
    WorldPicker& _picker;
    std::optional<Drag> _drag;
    Mode _mode = Mode::Object;
    MoveKind _moveKind = MoveKind::Translate;
};

}  // namespace nb::viewer::tools
