#pragma once

#include "viewer/render/rgba_image.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace nb::viewer::render {

/// A text label in the world: an image of the text, drawn on a rectangle that always faces
/// the camera (upright on the screen) and is depth-tested like the meshes, so a label
/// behind a mesh is hidden by it. Whoever fills the scene rasterizes the text.
struct RenderLabel {
    /// The text's coverage in alpha, rows top to bottom; red is 1 on the glyphs and 0 on
    /// a halo around them (drawn in haloColor). The scene drops the pixels once they are
    /// uploaded and keeps the size.
    RgbaImage image;
    /// Where the lower-left corner of the image sits, in world space.
    glm::vec3 anchor{0.0f};
    /// The image's height in world units; its width follows from its aspect ratio.
    float height = 1.0f;
    /// When > 0, the image's height in pixels instead, the same at every distance (labels
    /// of vertices, edges and faces), and the image's lower-left corner sits offsetPx
    /// from the anchor's place on the screen. Such a label is depth-tested at its anchor,
    /// pulled towards the eye by the label's extent, so the surface the anchor lies on
    /// does not cut it (an occluder closer to the anchor than that does not hide it).
    float heightPx = 0.0f;
    glm::vec2 offsetPx{0.0f};
    glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec3 haloColor{1.0f};
    bool visible = true;
};

}  // namespace nb::viewer::render
