#pragma once

#include "viewer/render/buffer_texture.h"

#include <cstdint>
#include <vector>

namespace nb::viewer::render {

/// Per-vertex normals of one mesh for smooth shading, as a buffer texture laid out like
/// the positions (one RGB32F texel per vertex slot, or three R32F texels).
///
/// A vertex's normal is the area-weighted sum of the normals of the triangles around it,
/// in their winding (a consistently oriented surface gets consistent normals). They are
/// computed from the mesh's GL buffers, read back whenever the geometry changed, so the
/// CPU keeps nothing between changes; the GPU keeps 12 bytes per vertex.
///
/// Not thread-safe; GL work with the mesh's context current.
class VertexNormals {
public:
    VertexNormals() = default;
    VertexNormals(const VertexNormals&) = delete;
    VertexNormals& operator=(const VertexNormals&) = delete;

    /// Makes the normals match the triangles in `triangleBuffer` (`triangleCount` times
    /// three uint32 slots) over the positions in `positionBuffer` (`vertexCount` float
    /// xyz) when `geometryVersion` differs from the previous call's; `xyzTexels` as in
    /// RenderMesh::prepareGpu. Slots beyond vertexCount are skipped. Returns the texture;
    /// binds GL_TEXTURE_BUFFER of the active unit to 0.
    GlName update(GlName positionBuffer, std::uint32_t vertexCount, GlName triangleBuffer,
                  std::uint32_t triangleCount, std::uint64_t geometryVersion, bool xyzTexels);

    std::uint64_t gpuBytes() const { return _normals.gpuBytes(); }

    /// Hands the GL names to the caller for deletion and forgets everything.
    void takeGlNames(std::vector<GlName>& buffers, std::vector<GlName>& textures);

private:
    BufferTexture _normals;
    std::uint64_t _geometryVersion = ~std::uint64_t{0};
};

}  // namespace nb::viewer::render
