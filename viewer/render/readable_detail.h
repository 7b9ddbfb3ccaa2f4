#pragma once
// Which of a mesh's vertices and edges are readable on screen: a mesh that draws them
// "where readable" (RenderMeshStyle::readableOnly, the default of meshes whose client did
// not choose) leaves out edges that are only a few pixels long and vertices that would
// cover each other, so that a dense surface shows shaded, not as a black silhouette, and
// its edges appear as the camera comes closer. Pure math, shared by the renderer and the
// SVG export.

#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

namespace nb::viewer::render {

/// The edges of a mesh with faces are drawn from this typical on-screen length (pixels) on.
inline constexpr float kReadableEdgePx = 5.0f;
/// Vertices of a mesh with faces or edges are drawn from this many of their diameters
/// apart on screen on.
inline constexpr float kReadableVertexSpacing = 2.0f;
/// The points of a dense point set shrink to half their spacing, down to this fraction of
/// their size.
inline constexpr float kSmallestPointScale = 0.25f;

struct ReadableElements {
    bool edges = true;
    bool vertices = true;
    float vertexScale = 1.0f;  ///< multiplies the vertices' sizes in pixels
};

/// The on-screen length in pixels of `lengthLocal` (in the mesh's own coordinates) at
/// `centreLocal`, seen through `viewFromLocal` and `clipFromView` in a viewport
/// `viewportHeightPx` high. Huge when the point is at or behind the eye.
inline float projectedLengthPx(float lengthLocal, const glm::vec3& centreLocal,
                               const glm::mat4& viewFromLocal, const glm::mat4& clipFromView,
                               float viewportHeightPx) {
    const glm::vec4 view = viewFromLocal * glm::vec4(centreLocal, 1.0f);
    const float w = (clipFromView * view).w;  // the depth in perspective, 1 in orthographic
    if (!(w > 1e-6f))
        return 1e30f;
    const glm::vec3 axis(viewFromLocal[0]);  // the view is rigid: this is the mesh's scale
    const float scale = glm::sqrt(glm::dot(axis, axis));
    return lengthLocal * scale * clipFromView[1][1] * 0.5f * viewportHeightPx / w;
}

/// What to draw of a mesh with faces (`hasFaces`) and edges (`hasEdges`) whose elements
/// are `spacingPx` apart on screen (its typical edge's length, or for a point set the
/// typical distance between points), its vertices `vertexSizePx` wide. A mesh of edges
/// always shows its edges and a point set its points: they are what it is made of; the
/// points of a dense point set are drawn smaller.
inline ReadableElements readableElements(bool hasFaces, bool hasEdges, float spacingPx,
                                         float vertexSizePx) {
    ReadableElements r;
    r.edges = !hasFaces || spacingPx >= kReadableEdgePx;
    if (hasFaces || hasEdges) {
        r.vertices = spacingPx >= kReadableVertexSpacing * vertexSizePx;
    } else if (vertexSizePx > 0.0f) {
        r.vertexScale = glm::clamp(0.5f * spacingPx / vertexSizePx, kSmallestPointScale, 1.0f);
    }
    return r;
}

/// What a mesh drawn "where readable" shows: a mesh with faces (`hasFaces`) and edges
/// (`hasEdges`) whose typical edge is `typicalEdgeLength` long, `vertexCount` vertices
/// between `low` and `high` (its own coordinates), vertices `vertexSizePx` wide.
inline ReadableElements readableElementsInView(bool hasFaces, bool hasEdges,
                                               float typicalEdgeLength, std::uint32_t vertexCount,
                                               const glm::vec3& low, const glm::vec3& high,
                                               float vertexSizePx, const glm::mat4& viewFromLocal,
                                               const glm::mat4& clipFromView,
                                               float viewportHeightPx) {
    // A point set's points are about its extent / sqrt(count) apart (a surface's worth); a
    // single point, or points all in one place, have room.
    const float extent = glm::length(high - low);
    const bool pointSet = !hasFaces && !hasEdges;
    if (pointSet && (vertexCount < 2 || !(extent > 0.0f)))
        return {};
    const float spacing = pointSet ? extent / glm::sqrt(float(vertexCount)) : typicalEdgeLength;
    const float spacingPx = projectedLengthPx(spacing, 0.5f * (low + high), viewFromLocal,
                                              clipFromView, viewportHeightPx);
    return readableElements(hasFaces, hasEdges, spacingPx, vertexSizePx);
}

}  // namespace nb::viewer::render
