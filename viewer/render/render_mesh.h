#pragma once

#include "viewer/render/gpu_buffer.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace nb::viewer::render {

class TriangleDepthOrder;
class VertexNormals;

/// An RGBA color, 8 bits per channel, as the GPU stores it. Alpha 0 hides the element.
struct Rgba8 {
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;
    std::uint8_t a = 255;
    friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

/// How faces are shaded. Every model uses the flat normal of the triangle unless the style
/// asks for smooth normals; the highlights of the specular models are evaluated per
/// pixel, so a large face shows a spot.
enum class FaceShading : std::uint8_t {
    Lit,           ///< three directional lights (Lambert)
    BlinnPhong,    ///< Lambert plus a Blinn-Phong highlight of each light
    CookTorrance,  ///< Lambert plus a microfacet highlight (GGX, Smith-Schlick, Schlick)
    Unlit,         ///< the face color as is
};

/// In which order the faces of a transparent mesh are blended.
///
/// Blending is exact only back to front. Transparent meshes are drawn after the opaque
/// ones, back to front by the view depth of their box's centre (exact for meshes that do
/// not overlap in depth); within a mesh this says how its own triangles are ordered.
enum class TransparencyOrder : std::uint8_t {
    SlotOrder,        ///< triangles in slot order: right only where they do not overlap
    BackThenFront,    ///< faces turned away from the eye first, then the others (GL culling):
                      ///< exact for a convex surface. The outside is given by `culling`;
                      ///< without one, counter-clockwise seen from outside is assumed
    SortedTriangles,  ///< triangles back to front by the view depth of their centroids,
                      ///< sorted again when the view's depth axis or the geometry changes
    DepthPeeling,     ///< exact per pixel: layers peeled front to back (up to
                      ///< Renderer::kMaxPeelLayers), blended before other transparent meshes
};

/// Which faces may be skipped when the whole mesh lies beyond the near plane.
///
/// A closed, consistently oriented surface seen from outside shows only the faces turned
/// towards the eye, so the others can be culled without changing the image; that halves
/// the triangles the GPU rasterizes. Whoever knows the topology (the scene sync) says which
/// side is the outside; the renderer still draws both sides of a mesh that is transparent
/// or that the near plane cuts into (the eye inside it), and swaps the sides under a
/// mirroring transform.
enum class FaceCulling : std::uint8_t {
    None,       ///< draw every face (open surfaces, inconsistent winding, hidden faces)
    BackOfCcw,  ///< faces run counter-clockwise seen from outside: skip the clockwise ones
    BackOfCw,   ///< inside out: faces run clockwise seen from outside
};

/// How vertices and edges are drawn.
enum class ElementStyle : std::uint8_t {
    Lines,       ///< squares and lines of one size each (RenderMeshStyle::vertexSizePx,
                 ///< edgeWidthPx): the elements' own sizes are ignored
    Billboards,  ///< discs and quads facing the eye, each of its own size in pixels
    Impostors,   ///< lit, depth-correct spheres and cylinders, each of its own diameter
                 ///< in world units
};

/// Per-mesh drawing settings; cheap to change every frame.
struct RenderMeshStyle {
    bool visible = true;
    bool showVertices = true;
    bool showEdges = true;
    bool showFaces = true;
    FaceShading shading = FaceShading::Lit;
    /// Lights each corner with its vertex's normal (the area-weighted mean of its
    /// triangles' normals) and interpolates, instead of one normal per triangle.
    bool smoothNormals = false;
    FaceCulling culling = FaceCulling::None;
    float transparency = 0.0f;  ///< 0 opaque … 1 invisible
    /// Used while transparency > 0; opaque meshes are drawn in any order.
    TransparencyOrder transparencyOrder = TransparencyOrder::SlotOrder;
    ElementStyle elements = ElementStyle::Billboards;
    /// Draws the edges behind faces drawn before them (this mesh's and earlier meshes')
    /// dashed, without writing depth.
    bool hiddenLines = false;
    /// Every edge's width under ElementStyle::Lines, and of the edges of a mesh without edge
    /// widths (see RenderMesh::resizeEdges) in the style's unit.
    float edgeWidthPx = 1.5f;
    float vertexSizePx = 4.0f;  ///< every vertex's size under ElementStyle::Lines (pixels)
    glm::mat4 worldFromLocal{1.0f};
    /// Draws the vertices and edges only while they are readable on screen
    /// (readable_detail.h), judged by `typicalEdgeLength` (the mesh's own units).
    bool readableOnly = false;
    float typicalEdgeLength = 0.0f;
    /// Highlight: every drawn color becomes mix(color, tint.rgb, tint.a); alpha 0 = none.
    glm::vec4 tint{0.0f};
};

/// Bytes the mesh occupies in GL buffers, and what it has uploaded so far.
struct RenderMeshStats {
    std::uint64_t gpuBytes = 0;       ///< sum of the GL buffers' capacities
    std::uint64_t uploadedBytes = 0;  ///< CPU→GL payload bytes since creation
    std::uint64_t subDataCalls = 0;   ///< glBufferSubData calls since creation
};

/// The renderer's copy of one mesh: slot-indexed arrays living in GL buffers.
///
/// Vertices, edges and triangles are addressed by dense slot numbers chosen by whoever
/// fills the mesh (the scene sync maps the world's element ids to slots). Every write is
/// queued and reaches the GPU at the next frame as glBufferSubData of just the written
/// bytes. Layout per element, compact on purpose: vertex = float position (12 B) + RGBA8
/// color (4 B) + float size (4 B); triangle = three uint32 slots (12 B) + RGBA8 color (4 B);
/// edge = two uint32 slots (8 B) + RGBA8 color (4 B) + float width (4 B, optional). Faces are drawn
/// without an index buffer or per-face vertices: the vertex shader reads its triangle's slots,
/// positions and color through texture buffers, so vertices are never duplicated per face and the
/// flat normal costs no memory. Triangle and edge slots must name vertex slots below vertexCount();
/// alpha 0 hides an element.
///
/// Not thread-safe. GL work happens only in prepareGpu()/releaseGl() with the renderer's
/// context current.
class RenderMesh {
public:
    RenderMesh();
    ~RenderMesh();
    RenderMesh(const RenderMesh&) = delete;
    RenderMesh& operator=(const RenderMesh&) = delete;

    RenderMeshStyle style;

    /// Sets the number of vertex slots; slots below the old count keep their data.
    /// Without `withAttributes` only positions are kept (colors and sizes are freed): a
    /// mesh that does not show its vertices needs no point data on the GPU.
    void resizeVertices(std::uint32_t count, bool withAttributes = true);
    /// Whether vertex colors and sizes exist for every vertex slot (points can be drawn).
    bool hasVertexAttributes() const { return _vertexAttributeCount == _vertexCount; }
    void writeVertexPositions(std::uint32_t first, std::span<const glm::vec3> positions);
    /// Colors and sizes expect hasVertexAttributes().
    void writeVertexColors(std::uint32_t first, std::span<const Rgba8> colors);
    void writeVertexSizes(std::uint32_t first, std::span<const float> sizesPx);

    /// Sets the number of edge slots; slots below the old count keep their data. Without
    /// `withWidths` the edges keep no widths (which are freed) and are drawn
    /// style.edgeWidthPx wide: a mesh whose edges all have the default width needs none.
    void resizeEdges(std::uint32_t count, bool withWidths = true);
    /// Whether every edge slot has a width (see resizeEdges).
    bool hasEdgeWidths() const { return _edgeWidthCount == _edgeCount; }
    void writeEdges(std::uint32_t first, std::span<const glm::uvec2> vertexSlots);
    void writeEdgeColors(std::uint32_t first, std::span<const Rgba8> colors);
    /// Each edge's own width: pixels for ElementStyle::Billboards, world units (the
    /// cylinder's diameter) for ElementStyle::Impostors; unused by ElementStyle::Lines.
    /// Expects hasEdgeWidths().
    void writeEdgeWidths(std::uint32_t first, std::span<const float> widths);

    void resizeTriangles(std::uint32_t count);
    void writeTriangles(std::uint32_t first, std::span<const glm::uvec3> vertexSlots);
    void writeTriangleColors(std::uint32_t first, std::span<const Rgba8> colors);

    /// A box around every position written since the last clearPositionBounds(); it only
    /// grows, so it may be larger than the mesh but never smaller. Empty: min > max.
    glm::vec3 positionBoundsMin() const { return _boundsMin; }
    glm::vec3 positionBoundsMax() const { return _boundsMax; }
    /// Forgets the box; the caller is about to write every position again.
    void clearPositionBounds();

    std::uint32_t vertexCount() const { return _vertexCount; }
    std::uint32_t edgeCount() const { return _edgeCount; }
    std::uint32_t triangleCount() const { return _triangleCount; }

    /// Counts every change of positions or triangle corners (and of their counts).
    std::uint64_t geometryVersion() const { return _geometryVersion; }

    RenderMeshStats stats() const;

    /// What slots [first, first + count) hold, read from the writes that have not reached the
    /// GPU yet; nullopt if some of those bytes were uploaded already or never written (the
    /// mesh keeps no CPU copy of uploaded data). Before the first prepareGpu() this is the
    /// mesh's whole content: tests of whoever fills the mesh read it without a GL context.
    std::optional<std::vector<glm::vec3>> queuedVertexPositions(std::uint32_t first,
                                                                std::uint32_t count) const;
    std::optional<std::vector<Rgba8>> queuedVertexColors(std::uint32_t first,
                                                         std::uint32_t count) const;
    std::optional<std::vector<glm::uvec2>> queuedEdges(std::uint32_t first,
                                                       std::uint32_t count) const;
    std::optional<std::vector<Rgba8>> queuedEdgeColors(std::uint32_t first,
                                                       std::uint32_t count) const;
    std::optional<std::vector<glm::uvec3>> queuedTriangles(std::uint32_t first,
                                                           std::uint32_t count) const;
    std::optional<std::vector<Rgba8>> queuedTriangleColors(std::uint32_t first,
                                                           std::uint32_t count) const;

    /// Uploads queued writes and (re)builds vertex arrays and texture buffers as needed;
    /// returns the bytes uploaded. With `xyzTexels` the corner and position textures read
    /// three values per texel (RGB32UI / RGB32F: GL 4.0 or ARB_texture_buffer_object_rgb32),
    /// one otherwise. Expects the renderer's context to be current.
    std::uint64_t prepareGpu(bool xyzTexels = false);

    /// The triangle slots back to front as seen through `viewFromLocal` (an R32UI buffer
    /// texture, one slot per texel), sorted by the view depth of each triangle's centroid.
    /// Sorts only when the view's depth axis or geometryVersion() changed since the last
    /// call. While a mesh is sorted it keeps 20 bytes per triangle on the CPU (centroids and
    /// sort keys) and 4 on the GPU; prepareGpu() frees them once the style no longer asks
    /// for sorted triangles. Expects prepareGpu() done and the context current; binds
    /// GL_TEXTURE_BUFFER of the active texture unit to 0.
    GlName sortedTriangleTexture(const glm::mat4& viewFromLocal);
    /// The vertices' normals for style.smoothNormals (see VertexNormals), computed again
    /// only when geometryVersion() changed: a buffer texture laid out like
    /// positionTexture(). While used it costs 12 bytes per vertex on the GPU; prepareGpu()
    /// frees it once the style no longer asks for smooth normals. Expects prepareGpu() done
    /// and the context current; binds GL_TEXTURE_BUFFER of the active texture unit to 0.
    GlName vertexNormalTexture();
    /// How often sortedTriangleTexture() sorted since sorting began (0 while not sorted).
    std::uint64_t triangleSortCount() const;

    /// Appends every GL buffer, vertex array and texture name this mesh owns to the
    /// lists, forgets them and empties the mesh. The caller deletes them with the context
    /// current (the scene defers this to the next frame).
    void takeGlNames(std::vector<GlName>& buffers, std::vector<GlName>& vertexArrays,
                     std::vector<GlName>& textures);

    GlName edgeVertexArray() const { return _edgeVao; }
    GlName pointVertexArray() const { return _pointVao; }
    GlName triangleColorTexture() const { return _triangleColorTexture; }
    GlName edgeColorTexture() const { return _edgeColorTexture; }
    /// The edges' widths, one R32F texel per edge.
    GlName edgeWidthTexture() const { return _edgeWidthTexture; }
    /// The triangles' vertex slots: texel t is triangle t's three (RGB32UI), or, without
    /// xyz texels, texel 3t + k is its corner k (R32UI); see prepareGpu().
    GlName triangleCornerTexture() const { return _triangleCornerTexture; }
    /// The vertex positions: texel s is slot s's xyz (RGB32F), or, without xyz texels,
    /// texels 3s, 3s + 1, 3s + 2 are its coordinates (R32F); see prepareGpu().
    GlName positionTexture() const { return _positionTexture; }

private:
    std::uint64_t bufferGenerations() const;
    std::array<GpuBuffer*, 8> gpuBuffers();
    std::array<const GpuBuffer*, 8> gpuBuffers() const;

    std::uint32_t _vertexCount = 0;
    std::uint32_t _vertexAttributeCount = 0;
    std::uint32_t _edgeCount = 0;
    std::uint32_t _edgeWidthCount = 0;
    std::uint32_t _triangleCount = 0;

    GpuBuffer _positions;
    GpuBuffer _vertexColors;
    GpuBuffer _vertexSizes;
    GpuBuffer _edges;
    GpuBuffer _edgeColors;
    GpuBuffer _edgeWidths;
    GpuBuffer _triangles;
    GpuBuffer _triangleColors;

    GlName _edgeVao = 0;
    GlName _pointVao = 0;
    GlName _triangleColorTexture = 0;
    GlName _edgeColorTexture = 0;
    GlName _edgeWidthTexture = 0;
    GlName _triangleCornerTexture = 0;
    GlName _positionTexture = 0;
    std::uint64_t _boundGenerations = ~std::uint64_t{0};
    std::uint64_t _geometryVersion = 0;
    std::unique_ptr<TriangleDepthOrder> _depthOrder;  // only while sorted triangles are drawn
    std::unique_ptr<VertexNormals> _vertexNormals;    // only while smooth normals are drawn
    bool _xyzTexels = false;
    glm::vec3 _boundsMin{std::numeric_limits<float>::infinity()};
    glm::vec3 _boundsMax{-std::numeric_limits<float>::infinity()};
};

}  // namespace nb::viewer::render

namespace nb::viewer::render {

/// Appends the fan triangulation of the face cycle `cycleSlots` (vertex slots, counter-
/// clockwise): (v0, v1, v2), (v0, v2, v3), … — cycle.size() - 2 triangles, none for
/// fewer than three vertices. Fans are exact for convex faces, which is what meshes of
/// geometric algorithms have.
void appendFanTriangles(std::span<const std::uint32_t> cycleSlots, std::vector<glm::uvec3>& out);

}  // namespace nb::viewer::render
