#pragma once

// GL work on the renderer's side of the seam: included by render/'s sources only.
#include "viewer/render/gl_name.h"

#include <epoxy/gl.h>

#include <cstddef>
#include <vector>

namespace nb::viewer::render {

/// Reads the first `count` values of type T of the GL buffer `buffer` (0 or count 0: that
/// many zero values). For the rare CPU work on a mesh whose data lives only on the GPU.
/// Expects a current context; leaves GL_COPY_READ_BUFFER unbound.
template <typename T>
std::vector<T> readGlBuffer(GlName buffer, std::size_t count) {
    std::vector<T> values(count);
    if (buffer != 0 && count > 0) {
        glBindBuffer(GL_COPY_READ_BUFFER, buffer);
        glGetBufferSubData(GL_COPY_READ_BUFFER, 0, static_cast<GLsizeiptr>(count * sizeof(T)),
                           values.data());
        glBindBuffer(GL_COPY_READ_BUFFER, 0);
    }
    return values;
}

}  // namespace nb::viewer::render
