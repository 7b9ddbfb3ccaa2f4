// MeshProperties / TextProperties merging.
#include "nb/mesh_properties.h"
#include "nb/text_properties.h"

namespace nb {

namespace {

template <class T>
void take(std::optional<T>& into, const std::optional<T>& from) {
    if (from)
        into = from;
}

}  // namespace

void MeshProperties::merge(const MeshProperties& o) {
    take(name, o.name);
    take(renderMode, o.renderMode);
    take(shading, o.shading);
    take(transparencyMode, o.transparencyMode);
    take(opacity, o.opacity);
    take(visible, o.visible);
    take(worldPosition, o.worldPosition);
    take(worldScale, o.worldScale);
    take(defaultVertexColor, o.defaultVertexColor);
    take(defaultEdgeColor, o.defaultEdgeColor);
    take(defaultFaceColor, o.defaultFaceColor);
    take(defaultVertexSize, o.defaultVertexSize);
    take(defaultEdgeWidth, o.defaultEdgeWidth);
    take(elementStyle, o.elementStyle);
    take(hiddenLines, o.hiddenLines);
}

void TextProperties::merge(const TextProperties& o) {
    take(text, o.text);
    take(worldPosition, o.worldPosition);
    take(color, o.color);
    take(size, o.size);
    take(visible, o.visible);
}

}  // namespace nb
