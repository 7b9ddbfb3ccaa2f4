#pragma once

#include <glm/vec3.hpp>

namespace nb::viewer::render {

/// The tips of the gizmo's handles, which tell its mode.
enum class GizmoTips : int {
    Squares = 0,  ///< translate
    Discs = 1,    ///< scale
    Rings = 2,    ///< rotate
};

/// The transform gizmo as the renderer draws it: three axis handles (x red, y green, z
/// blue) from `originWorld`, each `lengthWorld` long with a square, disc or ring tip, over
/// everything else (no depth test). Whoever shows it decides where and how long (a
/// constant length on screen); the renderer only draws.
struct GizmoOverlay {
    glm::vec3 originWorld{0.0f};
    float lengthWorld = 1.0f;
    int highlightedAxis = -1;  ///< 0 x, 1 y, 2 z drawn bright; -1 none
    GizmoTips tips = GizmoTips::Squares;
};

}  // namespace nb::viewer::render
