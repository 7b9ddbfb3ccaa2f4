#include "viewer/world/entity_properties.h"

namespace nb::viewer {

void MeshPropertiesUpdate::applyTo(MeshProperties& p) const {
    if (name)
        p.name = *name;
    if (renderMode)
        p.renderMode = *renderMode;
    if (shading)
        p.shading = *shading;
    if (transparency)
        p.transparency = *transparency;
    if (opacity)
        p.opacity = *opacity;
    if (visible)
        p.visible = *visible;
    if (worldPosition)
        p.worldPosition = *worldPosition;
    if (worldScale)
        p.worldScale = *worldScale;
    if (defaultVertexColor)
        p.defaultVertexColor = *defaultVertexColor;
    if (defaultEdgeColor)
        p.defaultEdgeColor = *defaultEdgeColor;
    if (defaultFaceColor)
        p.defaultFaceColor = *defaultFaceColor;
    if (defaultVertexSize)
        p.defaultVertexSize = *defaultVertexSize;
    if (defaultEdgeWidth)
        p.defaultEdgeWidth = *defaultEdgeWidth;
    if (elementStyle)
        p.elementStyle = *elementStyle;
    if (hiddenLines)
        p.hiddenLines = *hiddenLines;
}

void TextPropertiesUpdate::applyTo(TextProperties& p) const {
    if (text)
        p.text = *text;
    if (worldPosition)
        p.worldPosition = *worldPosition;
    if (color)
        p.color = *color;
    if (size)
        p.size = *size;
    if (visible)
        p.visible = *visible;
}

}  // namespace nb::viewer

#include <cmath>
#include <string>

namespace nb::viewer {

namespace {

CommandResult fail(ErrorCode code, std::string field, std::string message) {
    return CommandError{code, std::move(field), std::move(message)};
}

CommandResult checkVec(const std::optional<glm::dvec3>& v, const char* field, bool positive) {
    if (!v)
        return std::nullopt;
    for (int k = 0; k < 3; ++k) {
        const double c = (*v)[k];
        if (!std::isfinite(c)) {
            return fail(ErrorCode::NotFinite, field, "component is not a finite number");
        }
        if (positive && c <= 0) {
            return fail(ErrorCode::OutOfRange, field,
                        "every component must be > 0, got " + std::to_string(c));
        }
    }
    return std::nullopt;
}

CommandResult checkColor(const std::optional<glm::vec4>& c, const char* field) {
    if (!c)
        return std::nullopt;
    for (int k = 0; k < 4; ++k) {
        if (!std::isfinite((*c)[k])) {
            return fail(ErrorCode::NotFinite, field, "colour component is not a finite number");
        }
        if ((*c)[k] < 0.0f || (*c)[k] > 1.0f) {
            return fail(ErrorCode::OutOfRange, field, "colour components must be in [0, 1]");
        }
    }
    return std::nullopt;
}

CommandResult checkNonNegative(const std::optional<float>& v, const char* field) {
    if (!v)
        return std::nullopt;
    if (!std::isfinite(*v))
        return fail(ErrorCode::NotFinite, field, "not a finite number");
    if (*v < 0)
        return fail(ErrorCode::OutOfRange, field, "must be >= 0");
    return std::nullopt;
}

}  // namespace

CommandResult validateMeshProperties(const MeshPropertiesUpdate& p) {
    if (p.renderMode && *p.renderMode > kRenderModeMask) {
        return fail(ErrorCode::OutOfRange, "render_mode",
                    "render mode " + std::to_string(*p.renderMode) +
                        " has bits other than vertices (1), edges (2), faces (4)");
    }
    if (p.opacity) {
        if (!std::isfinite(*p.opacity))
            return fail(ErrorCode::NotFinite, "opacity", "not finite");
        if (*p.opacity < 0 || *p.opacity > 1) {
            return fail(ErrorCode::OutOfRange, "opacity", "opacity must be in [0, 1]");
        }
    }
    if (auto e = checkVec(p.worldPosition, "world_position", false))
        return e;
    if (auto e = checkVec(p.worldScale, "world_scale", true))
        return e;
    if (auto e = checkColor(p.defaultVertexColor, "default_vertex_color"))
        return e;
    if (auto e = checkColor(p.defaultEdgeColor, "default_edge_color"))
        return e;
    if (auto e = checkColor(p.defaultFaceColor, "default_face_color"))
        return e;
    if (auto e = checkNonNegative(p.defaultVertexSize, "default_vertex_size"))
        return e;
    if (auto e = checkNonNegative(p.defaultEdgeWidth, "default_edge_width"))
        return e;
    return std::nullopt;
}

CommandResult validateTextProperties(const TextPropertiesUpdate& p) {
    if (auto e = checkVec(p.worldPosition, "world_position", false))
        return e;
    if (auto e = checkColor(p.color, "color"))
        return e;
    if (auto e = checkNonNegative(p.size, "size"))
        return e;
    return std::nullopt;
}

}  // namespace nb::viewer
