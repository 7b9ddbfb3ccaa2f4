#pragma once
// Per-entity properties of meshes and text labels, as full state and as partial updates
// (every field of an update is optional: only present fields change).

#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace nb::viewer {

// Bits of MeshProperties::renderMode.
enum RenderModeBits : std::uint32_t {
    kRenderVertices = 1,
    kRenderEdges = 2,
    kRenderFaces = 4,
    kRenderAll = 7,
    // Vertices and edges only while readable at the current zoom (the default).
    kRenderReadable = 8,
    kRenderModeMask = 15,
};

enum class ShadingMode : std::uint8_t {
    Default = 0,  // flat, Lambert
    Flat = 1,
    Smooth = 2,
    Lambert = 3,
    BlinnPhong = 4,
    CookTorrance = 5,
    Unlit = 6,
};

enum class TransparencyMode : std::uint8_t {
    Default = 0,  // opaque
    Opaque = 1,
    BackFront = 2,
    Sorted = 3,
    DepthPeeling = 4,
};

// How vertices and edges are drawn; values as the protocol's ElementStyle.
enum class ElementStyle : std::uint8_t {
    Default = 0,  // billboards
    Lines = 1,
    Billboards = 2,
    Impostors = 3,
};

struct MeshProperties {
    std::string name;
    std::uint32_t renderMode = kRenderAll | kRenderReadable;
    ShadingMode shading = ShadingMode::Default;
    TransparencyMode transparency = TransparencyMode::Default;
    float opacity = 1.0f;
    bool visible = true;
    glm::dvec3 worldPosition{0.0};
    glm::dvec3 worldScale{1.0};
    glm::vec4 defaultVertexColor{0.10f, 0.10f, 0.10f, 1.0f};
    glm::vec4 defaultEdgeColor{0.20f, 0.20f, 0.25f, 1.0f};
    glm::vec4 defaultFaceColor{0.70f, 0.75f, 0.85f, 1.0f};
    float defaultVertexSize = 8.0f;  // diameter in pixels
    float defaultEdgeWidth = 1.5f;
    ElementStyle elementStyle = ElementStyle::Default;
    bool hiddenLines = false;
};

struct MeshPropertiesUpdate {
    std::optional<std::string> name;
    std::optional<std::uint32_t> renderMode;
    std::optional<ShadingMode> shading;
    std::optional<TransparencyMode> transparency;
    std::optional<float> opacity;
    std::optional<bool> visible;
    std::optional<glm::dvec3> worldPosition;
    std::optional<glm::dvec3> worldScale;
    std::optional<glm::vec4> defaultVertexColor;
    std::optional<glm::vec4> defaultEdgeColor;
    std::optional<glm::vec4> defaultFaceColor;
    std::optional<float> defaultVertexSize;
    std::optional<float> defaultEdgeWidth;
    std::optional<ElementStyle> elementStyle;
    std::optional<bool> hiddenLines;

    void applyTo(MeshProperties& properties) const;
};

struct TextProperties {
    std::string text;
    glm::dvec3 worldPosition{0.0};
    glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
    float size = 0.1f;
    bool visible = true;
};

struct TextPropertiesUpdate {
    std::optional<std::string> text;
    std::optional<glm::dvec3> worldPosition;
    std::optional<glm::vec4> color;
    std::optional<float> size;
    std::optional<bool> visible;

    void applyTo(TextProperties& properties) const;
};

}  // namespace nb::viewer

#include "viewer/world/world_types.h"

namespace nb::viewer {

// Checks ranges (finite values, opacity in [0, 1], scale > 0, colours in [0, 1], sizes
// >= 0, render mode bits). The error field is relative to the properties message, e.g.
// "opacity".
CommandResult validateMeshProperties(const MeshPropertiesUpdate& properties);
CommandResult validateTextProperties(const TextPropertiesUpdate& properties);

}  // namespace nb::viewer
