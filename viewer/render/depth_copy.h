#pragma once

#include "viewer/render/gl_name.h"

#include <cstdint>

#include <glm/vec2.hpp>

namespace nb::viewer::render {

/// A single-sampled copy of the bound framebuffer's depth, as a texture shaders can read
/// (the frame's own depth may be multisampled). Pixel-sized labels read it at their
/// anchor to show exactly while the anchor is in view, whatever surface lies around it.
///
/// Not thread-safe; every call with the renderer's context current.
class DepthCopy {
public:
    DepthCopy() = default;
    ~DepthCopy() = default;  // GL objects go in releaseGl()
    DepthCopy(const DepthCopy&) = delete;
    DepthCopy& operator=(const DepthCopy&) = delete;

    /// Copies the depth of the framebuffer bound for drawing (`sizePx` large) into the
    /// texture and binds that framebuffer again. Returns false when the GL cannot make
    /// or fill the copy.
    bool copy(glm::ivec2 sizePx);
    GlName texture() const { return _texture; }

    /// Deletes the GL objects. Context must be current.
    void releaseGl();

private:
    glm::ivec2 _sizePx{0, 0};
    GlEnum _format = 0;
    GlName _texture = 0;
    GlName _framebuffer = 0;
};

}  // namespace nb::viewer::render
