#pragma once

#include "viewer/tools/world_picking.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace nb::viewer::tools {

/// Where the transform gizmo's handles are and which one is under the cursor. The gizmo
/// shows at the centre of what a grab would move (SelectionTool::grabCenterWorld): three
/// axis handles, x, y and z, each kLengthPx long on screen wherever the camera is. A left
/// press on a handle starts a grab constrained to its axis (the render view sends it to
/// the selection tool), so the handles, G with X / Y / Z and typed numbers all move the
/// vertices the same way. Pure math on a PickView: no Qt, no GL.
class TransformGizmo {
public:
    /// Length of a handle on screen, and how near the cursor must be to grasp it (pixels).
    static constexpr float kLengthPx = 90.0f;
    static constexpr float kGraspPx = 8.0f;

    /// The handles' origin (world) and their length in world units at that depth; nothing
    /// when the origin is behind the eye or off the view's rays.
    struct Placement {
        glm::dvec3 originWorld{0.0};
        double lengthWorld = 1.0;
    };
    static std::optional<Placement> place(const PickView& view, glm::dvec3 originWorld);

    /// The axis (0 x, 1 y, 2 z) whose handle is within kGraspPx of the cursor, nearest
    /// first; nothing when none is.
    static std::optional<int> handleAt(const PickView& view, const Placement& placement,
                                       glm::vec2 cursorPx);
    /// Where the handle of `axis` ends on screen (its tip), if it is in front of the eye.
    static std::optional<glm::vec2> tipPx(const PickView& view, const Placement& placement,
                                          int axis);
};

}  // namespace nb::viewer::tools
