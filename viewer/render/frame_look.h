#pragma once
// How a frame looks apart from the scene: its background and its lights. Plain values
// (no GL), shared by the renderer and by what draws the same view without it (the SVG
// export).

#include <array>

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

}  // namespace nb::viewer::render
