#pragma once

#include <glm/vec3.hpp>

namespace nb::viewer::render {

/// The transform gizmo as the renderer draws it: three axis handles (x red, y green, z
/// blue) from `originWorld`, each `lengthWorld` long with a square or round tip, over everything
/// else (no depth test). Whoever shows it decides where and how long (a constant length on
/// screen); the renderer only draws.
struct GizmoOverlay {
    glm::vec3 originWorld{0.0f};
    float lengthWorld = 1.0f;
    int highlightedAxis = -1;  ///< 0 x, 1 y, 2 z drawn bright; -1 none
    bool roundTips = false;    ///< round tips (scale) instead of square ones (translate)
};

}  // namespace nb::viewer::render
