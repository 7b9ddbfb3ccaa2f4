#pragma once

#include "viewer/input/camera.h"
#include "viewer/render/render_mesh.h"
#include "viewer/render/render_scene.h"
#include "viewer/render/renderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <vector>

namespace nb::viewer::render::testing {

/// Fills `mesh` with a polygon mesh: positions, face cycles (fan-triangulated), the
/// edges of the cycles, one color per face and per element kind, one size per kind.
inline void fillPolygonMesh(RenderMesh& mesh, const std::vector<glm::vec3>& positions,
                            const std::vector<std::vector<std::uint32_t>>& faces,
                            const std::vector<Rgba8>& faceColors, Rgba8 edgeColor,
                            Rgba8 vertexColor, float vertexSizePx, float edgeWidthPx = 1.5f) {
    const auto vertexCount = static_cast<std::uint32_t>(positions.size());
    mesh.resizeVertices(vertexCount);
    mesh.writeVertexPositions(0, positions);
    mesh.writeVertexColors(0, std::vector<Rgba8>(vertexCount, vertexColor));
    mesh.writeVertexSizes(0, std::vector<float>(vertexCount, vertexSizePx));
    std::vector<glm::uvec3> triangles;
    std::vector<Rgba8> triangleColors;
    std::vector<glm::uvec2> edges;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const std::size_t before = triangles.size();
        appendFanTriangles(faces[f], triangles);
        triangleColors.insert(triangleColors.end(), triangles.size() - before, faceColors[f]);
        for (std::size_t i = 0; i < faces[f].size(); ++i) {
            const std::uint32_t u = faces[f][i];
            const std::uint32_t v = faces[f][(i + 1) % faces[f].size()];
            if (u < v) {  // each edge of a closed mesh once
                edges.emplace_back(u, v);
            }
        }
    }
    mesh.resizeTriangles(static_cast<std::uint32_t>(triangles.size()));
    mesh.writeTriangles(0, triangles);
    mesh.writeTriangleColors(0, triangleColors);
    mesh.resizeEdges(static_cast<std::uint32_t>(edges.size()));
    mesh.writeEdges(0, edges);
    mesh.writeEdgeColors(0, std::vector<Rgba8>(edges.size(), edgeColor));
    mesh.writeEdgeWidths(0, std::vector<float>(edges.size(), edgeWidthPx));
}

/// Every edge of `mesh` `widthPx` wide.
inline void setEdgeWidths(RenderMesh& mesh, float widthPx) {
    mesh.writeEdgeWidths(0, std::vector<float>(mesh.edgeCount(), widthPx));
}

/// A unit cube (quads, counter-clockwise from outside) with six face colors.
inline void fillCube(RenderMesh& mesh) {
    const std::vector<glm::vec3> positions = {
        {-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f}, {-0.5f, 0.5f, -0.5f},
        {-0.5f, -0.5f, 0.5f},  {0.5f, -0.5f, 0.5f},  {0.5f, 0.5f, 0.5f},  {-0.5f, 0.5f, 0.5f}};
    const std::vector<std::vector<std::uint32_t>> faces = {
        {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    const std::vector<Rgba8> colors = {{220, 60, 60, 255},  {60, 180, 80, 255},
                                       {70, 110, 220, 255}, {230, 200, 60, 255},
                                       {200, 90, 200, 255}, {60, 200, 210, 255}};
    fillPolygonMesh(mesh, positions, faces, colors, {20, 20, 20, 255}, {250, 250, 250, 255}, 9.0f);
}

/// A regular pentagon prism's top: one 5-gon, to see the fan triangulation.
inline void fillPentagon(RenderMesh& mesh) {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> cycle;
    for (int i = 0; i < 5; ++i) {
        const float angle = glm::radians(90.0f + 72.0f * static_cast<float>(i));
        positions.emplace_back(std::cos(angle), std::sin(angle), 0.0f);
        cycle.push_back(static_cast<std::uint32_t>(i));
    }
    fillPolygonMesh(mesh, positions, {cycle}, {{240, 140, 40, 255}}, {30, 30, 90, 255},
                    {200, 20, 20, 255}, 12.0f);
}

/// FrameParams for `camera` and an image of `sizePx`.
inline FrameParams frameFor(const input::Camera& camera, glm::ivec2 sizePx) {
    FrameParams params;
    params.viewFromWorld = camera.viewFromWorld();
    params.clipFromView =
        camera.clipFromView(static_cast<float>(sizePx.x) / static_cast<float>(sizePx.y));
    params.viewportPx = sizePx;
    return params;
}

}  // namespace nb::viewer::render::testing
