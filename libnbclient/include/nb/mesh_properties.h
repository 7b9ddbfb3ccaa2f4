/// \file
/// Per-mesh display properties.
/// \ingroup entities
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "nb/color.h"
#include "nb/vec3.h"

namespace nb {

/// \addtogroup entities
/// @{

/// Which elements a mesh draws; combine with `|`. `RenderMode::None` draws nothing but
/// keeps the mesh selectable. With `Readable`, vertices and edges are drawn only while
/// they are readable at the current zoom (edges longer and vertices farther apart than a
/// few pixels on screen): a dense surface shows shaded, and its edges appear as you zoom
/// in. A mesh whose render mode is not set draws `All | Readable`.
enum class RenderMode : std::uint32_t {
    None = 0,
    Vertices = 1,
    Edges = 2,
    Faces = 4,
    All = 7,
    Readable = 8,
};
/// The union of two render modes.
constexpr RenderMode operator|(RenderMode a, RenderMode b) {
    return static_cast<RenderMode>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
/// The elements two render modes have in common.
constexpr RenderMode operator&(RenderMode a, RenderMode b) {
    return static_cast<RenderMode>(static_cast<std::uint32_t>(a) & static_cast<std::uint32_t>(b));
}
/// True when `mode` draws any of the elements in `bits`.
constexpr bool hasAny(RenderMode mode, RenderMode bits) {
    return (static_cast<std::uint32_t>(mode) & static_cast<std::uint32_t>(bits)) != 0;
}

/// How faces are lit by three lights fixed to the camera. Every mode but Smooth uses one
/// normal per triangle.
enum class ShadingMode : std::uint8_t {
    ViewerDefault,  ///< Lambert
    Flat,           ///< Lambert
    Smooth,         ///< Lambert with per-vertex normals, interpolated
    Lambert,
    BlinnPhong,    ///< Lambert plus a Blinn-Phong highlight
    CookTorrance,  ///< Lambert plus a microfacet (GGX) highlight
    Unlit,         ///< the face colour as is
};

/// How the faces of a mesh with opacity < 1 are ordered for blending (opacity 1 draws
/// opaque in every mode). Transparent meshes are drawn after the opaque ones, back to front
/// by the centres of their bounds.
enum class TransparencyMode : std::uint8_t {
    Opaque,        ///< a closed surface as BackFront, any other mesh in face order
    BackFront,     ///< back faces first, then front faces: exact for convex surfaces
    Sorted,        ///< triangles sorted back to front by the depth of their centroids
    DepthPeeling,  ///< exact per pixel (up to 8 layers), without antialiasing
};

/// How a mesh draws its vertices and edges; the sizes of vertices (diameters) and edges
/// (widths) mean pixels or world units depending on it.
enum class ElementStyle : std::uint8_t {
    ViewerDefault,  ///< Billboards
    Lines,          ///< squares and lines of the mesh's default size and width (pixels); the
                    ///< elements' own sizes are ignored
    Billboards,     ///< discs and quads facing the eye, each of its own size in pixels
    Impostors,      ///< lit, depth-correct spheres and cylinders, each of its own diameter in
                    ///< world units
};

/// Properties of a mesh. Only the fields that are set change; the session remembers the
/// union of everything set, so a reconnect re-sends the same look.
struct MeshProperties {
    /// The name shown in the outliner.
    std::optional<std::string> name{};
    /// Which elements are drawn.
    std::optional<RenderMode> renderMode{};
    /// How faces are lit.
    std::optional<ShadingMode> shading{};
    /// How transparent faces are ordered.
    std::optional<TransparencyMode> transparencyMode{};
    std::optional<float> opacity{};  ///< in [0, 1]
    /// Hidden meshes are neither drawn nor picked.
    std::optional<bool> visible{};
    /// Translation from the graph's local positions to the world.
    std::optional<Vec3> worldPosition{};
    std::optional<Vec3> worldScale{};  ///< every component > 0
    /// Colour of vertices without a colour of their own.
    std::optional<Color> defaultVertexColor{};
    /// Colour of edges without a colour of their own.
    std::optional<Color> defaultEdgeColor{};
    /// Colour of faces without a colour of their own.
    std::optional<Color> defaultFaceColor{};
    std::optional<float> defaultVertexSize{};  ///< diameter (see ElementStyle)
    std::optional<float> defaultEdgeWidth{};   ///< see ElementStyle
    /// How vertices and edges are drawn.
    std::optional<ElementStyle> elementStyle{};
    /// Draws the edges behind the faces dashed (the faces hide them otherwise).
    std::optional<bool> hiddenLines{};

    /// Sets every field that `other` sets.
    void merge(const MeshProperties& other);
    friend bool operator==(const MeshProperties&, const MeshProperties&) = default;
};

/// @}

}  // namespace nb
