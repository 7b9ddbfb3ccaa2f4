#pragma once

#include "render/rgba_image.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace nb::viewer::render {

/// A text label in the world: an image of the text, drawn on a rectangle that always faces
/// the camera (upright on the screen) and is depth-tested like the meshes, so a label
/// behind a mesh is hidden by it. Whoever fills the scene rasterizes the text.
struct RenderLabel {
    /// The text's coverage in alpha (rgb is ignored), rows top to bottom. The scene drops
    /// the pixels once they are uploaded and keeps the size.
    RgbaImage image;
    /// Where the lower-left corner of the image sits, in world space.
    glm::vec3 anchor{0.0f};
    /// The image's height in world units; its width follows from its aspect ratio.
    float height = 1.0f;
    glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
};

}  // namespace nb::viewer::render
