#pragma once

#include "viewer/render/gpu_buffer.h"

#include <cstdint>
#include <vector>

namespace nb::viewer::render {

/// A GpuBuffer that shaders read through a buffer texture; the texture follows the buffer
/// when it is reallocated. For per-mesh data that only some meshes need (a sorted triangle
/// order, vertex normals), so it exists only while they need it.
///
/// Not thread-safe; GL work with the owner's context current.
class BufferTexture {
public:
    BufferTexture() = default;
    BufferTexture(const BufferTexture&) = delete;
    BufferTexture& operator=(const BufferTexture&) = delete;

    /// Replaces the whole contents and uploads them at once.
    void upload(std::span<const std::byte> bytes);
    /// The texture, reading the buffer as `format`. Binds GL_TEXTURE_BUFFER of the active
    /// unit to 0 when it has to re-point it.
    GlName texture(GlEnum format);
    std::uint64_t gpuBytes() const { return _buffer.capacity(); }

    /// Hands the GL names to the caller for deletion and forgets them.
    void takeGlNames(std::vector<GlName>& buffers, std::vector<GlName>& textures);

private:
    GpuBuffer _buffer;
    GlName _texture = 0;
    std::uint64_t _boundGeneration = ~std::uint64_t{0};
    GlEnum _boundFormat = 0;  // GL_NONE
};

}  // namespace nb::viewer::render
