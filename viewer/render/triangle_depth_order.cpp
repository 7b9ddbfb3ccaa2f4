#include "viewer/render/triangle_depth_order.h"
#include "viewer/render/gl_read_back.h"

#include <algorithm>
#include <bit>
#include <span>

namespace nb::viewer::render {
namespace {

// Maps a float to an unsigned integer of the same order (negative ones flipped), so a
// depth and a slot sort as one integer.
std::uint32_t orderedBits(float value) {
    const auto bits = std::bit_cast<std::uint32_t>(value);
    return (bits & 0x80000000u) != 0 ? ~bits : bits | 0x80000000u;
}

}  // namespace

void TriangleDepthOrder::readCentroids(GlName positionBuffer, std::uint32_t vertexCount,
                                       GlName triangleBuffer, std::uint32_t triangleCount) {
    const auto positions = readGlBuffer<glm::vec3>(positionBuffer, vertexCount);
    const auto triangles = readGlBuffer<glm::uvec3>(triangleBuffer, triangleCount);
    _centroids.resize(triangleCount);
    auto at = [&](std::uint32_t slot) {
        return slot < vertexCount ? positions[slot] : glm::vec3(0.0f);
    };
    for (std::uint32_t t = 0; t < triangleCount; ++t) {
        const glm::uvec3 c = triangles[t];
        _centroids[t] = (at(c.x) + at(c.y) + at(c.z)) / 3.0f;
    }
}

void TriangleDepthOrder::update(GlName positionBuffer, std::uint32_t vertexCount,
                                GlName triangleBuffer, std::uint32_t triangleCount,
                                std::uint64_t geometryVersion, const glm::mat4& viewFromLocal) {
    // View-space z of a local point p is dot(depthAxis, p) + a constant of the view.
    const glm::vec3 depthAxis(viewFromLocal[0][2], viewFromLocal[1][2], viewFromLocal[2][2]);
    const bool geometryChanged = geometryVersion != _geometryVersion;
    if (geometryChanged) {
        readCentroids(positionBuffer, vertexCount, triangleBuffer, triangleCount);
        _geometryVersion = geometryVersion;
    }
    if (geometryChanged || depthAxis != _depthAxis) {
        _depthAxis = depthAxis;
        _keys.resize(_centroids.size());
        for (std::size_t t = 0; t < _centroids.size(); ++t) {
            // Ascending view z is back to front: the eye looks down -z.
            _keys[t] = std::uint64_t{orderedBits(glm::dot(depthAxis, _centroids[t]))} << 32 | t;
        }
        std::sort(_keys.begin(), _keys.end());
        std::vector<std::uint32_t> slots(_keys.size());
        std::transform(_keys.begin(), _keys.end(), slots.begin(),
                       [](std::uint64_t key) { return static_cast<std::uint32_t>(key); });
        _order.upload(std::as_bytes(std::span(slots)));
        ++_sortCount;
    }
}

GlName TriangleDepthOrder::texture() { return _order.texture(GL_R32UI); }

void TriangleDepthOrder::takeGlNames(std::vector<GlName>& buffers, std::vector<GlName>& textures) {
    _order.takeGlNames(buffers, textures);
    _centroids = {};
    _keys = {};
    _geometryVersion = ~std::uint64_t{0};
}

}  // namespace nb::viewer::render
