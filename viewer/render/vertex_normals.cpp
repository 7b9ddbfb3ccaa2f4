#include "viewer/render/vertex_normals.h"
#include "viewer/render/gl_read_back.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace nb::viewer::render {

GlName VertexNormals::update(GlName positionBuffer, std::uint32_t vertexCount,
                             GlName triangleBuffer, std::uint32_t triangleCount,
                             std::uint64_t geometryVersion, bool xyzTexels) {
    if (geometryVersion != _geometryVersion) {
        _geometryVersion = geometryVersion;
        const auto positions = readGlBuffer<glm::vec3>(positionBuffer, vertexCount);
        const auto triangles = readGlBuffer<glm::uvec3>(triangleBuffer, triangleCount);
        std::vector<glm::vec3> normals(vertexCount, glm::vec3(0.0f));
        for (const glm::uvec3& t : triangles) {
            if (t.x >= vertexCount || t.y >= vertexCount || t.z >= vertexCount) {
                continue;
            }
            // Twice the area times the unit normal: larger faces weigh more.
            const glm::vec3 n =
                glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
            normals[t.x] += n;
            normals[t.y] += n;
            normals[t.z] += n;
        }
        _normals.upload(std::as_bytes(std::span(normals)));
    }
    return _normals.texture(xyzTexels ? GL_RGB32F : GL_R32F);
}

void VertexNormals::takeGlNames(std::vector<GlName>& buffers, std::vector<GlName>& textures) {
    _normals.takeGlNames(buffers, textures);
    _geometryVersion = ~std::uint64_t{0};
}

}  // namespace nb::viewer::render
