#pragma once
// How a frame looks apart from the scene: its background and its lights. Plain values
// (no GL), shared by the renderer and by what draws the same view without it (the SVG
// export).

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/vec3.hpp>

namespace nb::viewer::render {

/// The vertical background gradient.
struct Background {
    glm::vec3 bottom{0.62f, 0.66f, 0.72f};
    glm::vec3 top{0.93f, 0.94f, 0.96f};
};

/// Three directional lights fixed to the camera (so every view is lit alike): Lambert,
/// plus a highlight for the specular FaceShading models.
struct Lighting {
    std::array<glm::vec3, 3> directionsInView{glm::vec3{-0.40f, 0.60f, 0.70f},
                                              glm::vec3{0.65f, 0.15f, 0.55f},
                                              glm::vec3{0.05f, -0.75f, 0.35f}};
    std::array<glm::vec3, 3> colors{glm::vec3{0.62f}, glm::vec3{0.32f}, glm::vec3{0.18f}};
    glm::vec3 ambient{0.16f};
};

/// The ground grid and the axes (r_grid): lines every `spacing` world units in the plane
/// through the origin normal to the up axis, `halfLines` of them each side of the origin,
/// and the x (red), y (green) and z (blue) axes from the origin to the grid's edge. Drawn
/// depth-tested before the meshes; off by default.
struct Grid {
    bool visible = false;
    int upAxis = 2;  ///< 2: z up (the grid in the xy-plane), 1: y up (the xz-plane)
    float spacing = 1.0f;
    int halfLines = 10;
    glm::vec3 color{0.55f, 0.57f, 0.60f};
};

/// A visible grid for content reaching `extentFromOrigin` world units from the origin:
/// a power of ten as spacing, and enough lines to cover the content (2 to 20 each side).
inline Grid gridFor(float extentFromOrigin, int upAxis) {
    Grid grid;
    grid.visible = true;
    grid.upAxis = upAxis;
    const float extent =
        std::isfinite(extentFromOrigin) && extentFromOrigin > 1e-6f ? extentFromOrigin : 1.0f;
    grid.spacing = std::pow(10.0f, std::floor(std::log10(extent)));
    grid.halfLines = std::clamp(int(std::ceil(extent / grid.spacing)) + 1, 2, 20);
    return grid;
}

}  // namespace nb::viewer::render
