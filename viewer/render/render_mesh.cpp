#include "viewer/render/render_mesh.h"

#include "viewer/render/triangle_depth_order.h"
#include "viewer/render/vertex_normals.h"

#include <epoxy/gl.h>

#include <array>
#include <cassert>
#include <limits>

#include <glm/common.hpp>

namespace nb::viewer::render {
namespace {

// Slots [first, first + count) of an array of T in `buffer`, from its queued writes.
template <typename T>
std::optional<std::vector<T>> readQueuedSlots(const GpuBuffer& buffer, std::uint32_t first,
                                              std::uint32_t count) {
    std::vector<T> values(count);
    if (!buffer.readQueued(std::size_t{first} * sizeof(T), std::as_writable_bytes(std::span(values)))) {
        return std::nullopt;
    }
    return values;
}

}  // namespace

std::optional<std::vector<glm::vec3>> RenderMesh::queuedVertexPositions(std::uint32_t first,
                                                                        std::uint32_t count) const {
    return readQueuedSlots<glm::vec3>(_positions, first, count);
}

std::optional<std::vector<Rgba8>> RenderMesh::queuedVertexColors(std::uint32_t first,
                                                                 std::uint32_t count) const {
    return readQueuedSlots<Rgba8>(_vertexColors, first, count);
}

std::optional<std::vector<glm::uvec2>> RenderMesh::queuedEdges(std::uint32_t first,
                                                               std::uint32_t count) const {
    return readQueuedSlots<glm::uvec2>(_edges, first, count);
}

std::optional<std::vector<Rgba8>> RenderMesh::queuedEdgeColors(std::uint32_t first,
                                                               std::uint32_t count) const {
    return readQueuedSlots<Rgba8>(_edgeColors, first, count);
}

std::optional<std::vector<glm::uvec3>> RenderMesh::queuedTriangles(std::uint32_t first,
                                                                   std::uint32_t count) const {
    return readQueuedSlots<glm::uvec3>(_triangles, first, count);
}

std::optional<std::vector<Rgba8>> RenderMesh::queuedTriangleColors(std::uint32_t first,
                                                                   std::uint32_t count) const {
    return readQueuedSlots<Rgba8>(_triangleColors, first, count);
}

namespace {

template <typename T>
void writeSlots(GpuBuffer& buffer, std::uint32_t first, std::span<const T> values,
                std::uint32_t count) {
    assert(first + values.size() <= count);
    (void)count;
    buffer.write(std::size_t{first} * sizeof(T), std::as_bytes(values));
}

// Re-points a texture buffer at `buffer`, read as `format`. An empty buffer has no GL name
// yet; a texture buffer without storage reads zeros (alpha 0 = hidden), which is what an
// empty mesh needs.
void attachTextureBuffer(GLuint& texture, const GpuBuffer& buffer, GLenum format) {
    if (texture == 0) {
        glGenTextures(1, &texture);
    }
    glBindTexture(GL_TEXTURE_BUFFER, texture);
    glTexBuffer(GL_TEXTURE_BUFFER, format, buffer.id());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
}

// Hands the GL names of an optional per-mesh helper to the lists and drops it.
template <typename Helper>
void releaseHelper(std::unique_ptr<Helper>& helper, std::vector<GLuint>& buffers,
                   std::vector<GLuint>& textures) {
    if (helper) {
        helper->takeGlNames(buffers, textures);
        helper.reset();
    }
}

}  // namespace

RenderMesh::RenderMesh() = default;

std::array<GpuBuffer*, 8> RenderMesh::gpuBuffers() {
    return {&_positions,  &_vertexColors, &_vertexSizes, &_edges,
            &_edgeColors, &_edgeWidths,   &_triangles,   &_triangleColors};
}

std::array<const GpuBuffer*, 8> RenderMesh::gpuBuffers() const {
    return {&_positions,  &_vertexColors, &_vertexSizes, &_edges,
            &_edgeColors, &_edgeWidths,   &_triangles,   &_triangleColors};
}
RenderMesh::~RenderMesh() = default;

void RenderMesh::resizeVertices(std::uint32_t count, bool withAttributes) {
    ++_geometryVersion;
    _vertexCount = count;
    _vertexAttributeCount = withAttributes ? count : 0;
    _positions.resize(std::size_t{count} * sizeof(glm::vec3));
    _vertexColors.resize(std::size_t{_vertexAttributeCount} * sizeof(Rgba8));
    _vertexSizes.resize(std::size_t{_vertexAttributeCount} * sizeof(float));
}

void RenderMesh::writeVertexPositions(std::uint32_t first, std::span<const glm::vec3> positions) {
    writeSlots(_positions, first, positions, _vertexCount);
    ++_geometryVersion;
    for (const glm::vec3& p : positions) {
        _boundsMin = glm::min(_boundsMin, p);
        _boundsMax = glm::max(_boundsMax, p);
    }
}

void RenderMesh::clearPositionBounds() {
    _boundsMin = glm::vec3(std::numeric_limits<float>::infinity());
    _boundsMax = -_boundsMin;
}

void RenderMesh::writeVertexColors(std::uint32_t first, std::span<const Rgba8> colors) {
    writeSlots(_vertexColors, first, colors, _vertexAttributeCount);
}

void RenderMesh::writeVertexSizes(std::uint32_t first, std::span<const float> sizesPx) {
    writeSlots(_vertexSizes, first, sizesPx, _vertexAttributeCount);
}

void RenderMesh::resizeEdges(std::uint32_t count, bool withWidths) {
    _edgeCount = count;
    _edgeWidthCount = withWidths ? count : 0;
    _edges.resize(std::size_t{count} * sizeof(glm::uvec2));
    _edgeColors.resize(std::size_t{count} * sizeof(Rgba8));
    _edgeWidths.resize(std::size_t{_edgeWidthCount} * sizeof(float));
}

void RenderMesh::writeEdges(std::uint32_t first, std::span<const glm::uvec2> vertexSlots) {
    writeSlots(_edges, first, vertexSlots, _edgeCount);
}

void RenderMesh::writeEdgeColors(std::uint32_t first, std::span<const Rgba8> colors) {
    writeSlots(_edgeColors, first, colors, _edgeCount);
}

void RenderMesh::writeEdgeWidths(std::uint32_t first, std::span<const float> widths) {
    writeSlots(_edgeWidths, first, widths, _edgeWidthCount);
}

void RenderMesh::resizeTriangles(std::uint32_t count) {
    ++_geometryVersion;
    _triangleCount = count;
    _triangles.resize(std::size_t{count} * sizeof(glm::uvec3));
    _triangleColors.resize(std::size_t{count} * sizeof(Rgba8));
}

void RenderMesh::writeTriangles(std::uint32_t first, std::span<const glm::uvec3> vertexSlots) {
    writeSlots(_triangles, first, vertexSlots, _triangleCount);
    ++_geometryVersion;
}

void RenderMesh::writeTriangleColors(std::uint32_t first, std::span<const Rgba8> colors) {
    writeSlots(_triangleColors, first, colors, _triangleCount);
}

RenderMeshStats RenderMesh::stats() const {
    RenderMeshStats result;
    for (const GpuBuffer* b : gpuBuffers()) {
        result.gpuBytes += b->capacity();
        result.uploadedBytes += b->uploadedBytes();
        result.subDataCalls += b->subDataCalls();
    }
    if (_depthOrder) {
        result.gpuBytes += _depthOrder->gpuBytes();
    }
    if (_vertexNormals) {
        result.gpuBytes += _vertexNormals->gpuBytes();
    }
    return result;
}

std::uint64_t RenderMesh::bufferGenerations() const {
    // Generations only grow, so their sum changes whenever any buffer was reallocated.
    std::uint64_t sum = 0;
    for (const GpuBuffer* b : gpuBuffers()) {
        sum += b->generation();
    }
    return sum;
}

GLuint RenderMesh::sortedTriangleTexture(const glm::mat4& viewFromLocal) {
    if (!_depthOrder) {
        _depthOrder = std::make_unique<TriangleDepthOrder>();
    }
    _depthOrder->update(_positions.id(), _vertexCount, _triangles.id(), _triangleCount,
                        _geometryVersion, viewFromLocal);
    return _depthOrder->texture();
}

GLuint RenderMesh::vertexNormalTexture() {
    if (!_vertexNormals) {
        _vertexNormals = std::make_unique<VertexNormals>();
    }
    return _vertexNormals->update(_positions.id(), _vertexCount, _triangles.id(), _triangleCount,
                                  _geometryVersion, _xyzTexels);
}

std::uint64_t RenderMesh::triangleSortCount() const {
    return _depthOrder ? _depthOrder->sortCount() : 0;
}

std::uint64_t RenderMesh::prepareGpu(bool xyzTexels) {
    // Depth peeling falls back to sorted triangles where it cannot peel (see Renderer).
    const bool sorts = style.transparency > 0.0f &&
                       (style.transparencyOrder == TransparencyOrder::SortedTriangles ||
                        style.transparencyOrder == TransparencyOrder::DepthPeeling);
    if ((_depthOrder && !sorts) || (_vertexNormals && !style.smoothNormals)) {
        std::vector<GLuint> buffers;
        std::vector<GLuint> textures;
        if (!sorts) {
            releaseHelper(_depthOrder, buffers, textures);
        }
        if (!style.smoothNormals) {
            releaseHelper(_vertexNormals, buffers, textures);
        }
        glDeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
        glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
    }
    std::uint64_t uploaded = 0;
    for (GpuBuffer* b : gpuBuffers()) {
        if (b->hasPendingWrites()) {
            const std::uint64_t before = b->uploadedBytes();
            b->flush();
            uploaded += b->uploadedBytes() - before;
        }
    }
    const std::uint64_t generations = bufferGenerations();
    if (generations == _boundGenerations && xyzTexels == _xyzTexels) {
        return uploaded;
    }
    _boundGenerations = generations;
    _xyzTexels = xyzTexels;
    if (_edgeVao == 0) {
        GLuint arrays[2];
        glGenVertexArrays(2, arrays);
        _edgeVao = arrays[0];
        _pointVao = arrays[1];
    }
    auto bindPositions = [&](GLuint vao, const GpuBuffer& indices) {
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, _positions.id());
        if (_positions.id() != 0) {
            glEnableVertexAttribArray(0);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
        } else {
            glDisableVertexAttribArray(0);
        }
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.id());
    };
    bindPositions(_edgeVao, _edges);
    bindPositions(_pointVao, GpuBuffer{});
    if (_vertexColors.id() != 0 && _vertexSizes.id() != 0) {
        glBindVertexArray(_pointVao);
        glBindBuffer(GL_ARRAY_BUFFER, _vertexColors.id());
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Rgba8), nullptr);
        glBindBuffer(GL_ARRAY_BUFFER, _vertexSizes.id());
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
    } else {
        glDisableVertexAttribArray(1);
        glDisableVertexAttribArray(2);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    attachTextureBuffer(_triangleColorTexture, _triangleColors, GL_RGBA8);
    attachTextureBuffer(_edgeColorTexture, _edgeColors, GL_RGBA8);
    attachTextureBuffer(_edgeWidthTexture, _edgeWidths, GL_R32F);
    // Faces read their corners and positions themselves (see faces.vert): a triangle's three
    // slots and a vertex's xyz each in one texel, or one value per texel, so the buffers
    // keep their tight layout either way.
    attachTextureBuffer(_triangleCornerTexture, _triangles, xyzTexels ? GL_RGB32UI : GL_R32UI);
    attachTextureBuffer(_positionTexture, _positions, xyzTexels ? GL_RGB32F : GL_R32F);
    return uploaded;
}

void RenderMesh::takeGlNames(std::vector<GLuint>& buffers, std::vector<GLuint>& vertexArrays,
                             std::vector<GLuint>& textures) {
    for (GpuBuffer* b : gpuBuffers()) {
        if (GLuint name = b->takeGlName(); name != 0) {
            buffers.push_back(name);
        }
    }
    for (GLuint* name : {&_edgeVao, &_pointVao}) {
        if (*name != 0) {
            vertexArrays.push_back(*name);
            *name = 0;
        }
    }
    releaseHelper(_depthOrder, buffers, textures);
    releaseHelper(_vertexNormals, buffers, textures);
    for (GLuint* name : {&_triangleColorTexture, &_edgeColorTexture, &_edgeWidthTexture,
                         &_triangleCornerTexture, &_positionTexture}) {
        if (*name != 0) {
            textures.push_back(*name);
            *name = 0;
        }
    }
    _vertexCount = _vertexAttributeCount = _edgeCount = _edgeWidthCount = _triangleCount = 0;
    _boundGenerations = ~std::uint64_t{0};
    clearPositionBounds();
}

}  // namespace nb::viewer::render

namespace nb::viewer::render {

void appendFanTriangles(std::span<const std::uint32_t> cycleSlots, std::vector<glm::uvec3>& out) {
    for (std::size_t i = 2; i < cycleSlots.size(); ++i) {
        out.emplace_back(cycleSlots[0], cycleSlots[i - 1], cycleSlots[i]);
    }
}

}  // namespace nb::viewer::render
