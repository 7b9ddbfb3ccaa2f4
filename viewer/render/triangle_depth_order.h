#pragma once

#include "viewer/render/buffer_texture.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace nb::viewer::render {

/// The back-to-front order of one mesh's triangles for the current view, as a buffer
/// texture of triangle slots that faces.vert reads in place of its own triangle number.
///
/// Sorting needs the triangles' centroids on the CPU, and a RenderMesh keeps no CPU copy
/// of its buffers: the centroids are read back from the mesh's GL buffers whenever the
/// geometry changed (rare next to view changes) and kept while the mesh is drawn sorted.
/// Between geometry changes a new view costs one sort of 64-bit keys (depth, slot), and
/// nothing at all when only the view's translation changed, which moves every depth alike.
/// Ties keep slot order, so images are reproducible. Memory: 20 bytes per triangle on the
/// CPU (centroid and key), 4 on the GPU.
///
/// Not thread-safe; GL work with the mesh's context current.
class TriangleDepthOrder {
public:
    TriangleDepthOrder() = default;
    TriangleDepthOrder(const TriangleDepthOrder&) = delete;
    TriangleDepthOrder& operator=(const TriangleDepthOrder&) = delete;

    /// Makes the order match `viewFromLocal` for the triangles in `triangleBuffer`
    /// (`triangleCount` times three uint32 vertex slots) over the positions in
    /// `positionBuffer` (`vertexCount` float xyz). Reads both back when `geometryVersion`
    /// differs from the previous call's. Expects both buffers uploaded; a slot beyond
    /// vertexCount counts as the origin.
    void update(GlName positionBuffer, std::uint32_t vertexCount, GlName triangleBuffer,
                std::uint32_t triangleCount, std::uint64_t geometryVersion,
                const glm::mat4& viewFromLocal);

    /// R32UI buffer texture: texel i is the slot of the i-th triangle to draw. Binds
    /// GL_TEXTURE_BUFFER of the active unit to 0.
    GlName texture();
    std::uint64_t gpuBytes() const { return _order.gpuBytes(); }
    /// How often the triangles were sorted (a frame whose view did not turn sorts nothing).
    std::uint64_t sortCount() const { return _sortCount; }

    /// Hands the GL names to the caller for deletion and forgets everything.
    void takeGlNames(std::vector<GlName>& buffers, std::vector<GlName>& textures);

private:
    void readCentroids(GlName positionBuffer, std::uint32_t vertexCount, GlName triangleBuffer,
                       std::uint32_t triangleCount);

    std::vector<glm::vec3> _centroids;
    std::vector<std::uint64_t> _keys;
    BufferTexture _order;
    std::uint64_t _geometryVersion = ~std::uint64_t{0};
    glm::vec3 _depthAxis{0.0f};
    std::uint64_t _sortCount = 0;
};

}  // namespace nb::viewer::render
