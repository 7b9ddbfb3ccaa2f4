#include "viewer/scene/scene_sync.h"

#include "viewer/scene/label_image.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace nb::viewer::scene {
namespace {

std::uint8_t channel(float value) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

render::Rgba8 toRgba8(const glm::vec4& color) {
    return {channel(color.r), channel(color.g), channel(color.b), channel(color.a)};
}

render::Rgba8 unpack(std::uint32_t packed) {
    return {static_cast<std::uint8_t>(packed >> 24), static_cast<std::uint8_t>(packed >> 16),
            static_cast<std::uint8_t>(packed >> 8), static_cast<std::uint8_t>(packed)};
}

// Hidden elements keep their slot but draw nothing: the shaders drop alpha 0. An
// element's own alpha 0 would hide it too, so a visible one gets at least alpha 1.
render::Rgba8 shown(render::Rgba8 color, std::uint8_t state) {
    const bool visible = (state & kStateAlive) && (state & kStateVisible);
    if (!visible) {
        return {0, 0, 0, 0};
    }
    color.a = std::max<std::uint8_t>(color.a, 1);
    return color;
}

render::Rgba8 elementColor(std::span<const std::uint32_t> colors, std::uint8_t state,
                           std::uint32_t slot, render::Rgba8 fallback) {
    if ((state & kStateOwnColor) && slot < colors.size()) {
        return unpack(colors[slot]);
    }
    return fallback;
}

constexpr std::uint8_t kColorBits = kChangedColor | kChangedState;
constexpr std::uint8_t kAllBits = 0xFF;

// Elements converted per step: big enough for one glBufferSubData per range (the GPU
// buffer joins consecutive writes), small enough that scratch memory stays ~1 MB.
constexpr std::uint32_t kChunk = 1u << 16;

// Faces seen only from outside may be culled: a closed, consistently oriented surface with
// every face shown, and a known inside (see render::FaceCulling).
render::FaceCulling cullingOf(const MeshGraph& graph) {
    if (!graph.isClosedSurface() || graph.hiddenFaceCount() > 0) {
        return render::FaceCulling::None;
    }
    switch (graph.orientation()) {
        case 1:
            return render::FaceCulling::BackOfCcw;
        case -1:
            return render::FaceCulling::BackOfCw;
        default:
            return render::FaceCulling::None;
    }
}

render::FaceShading shadingOf(ShadingMode mode) {
    switch (mode) {
        case ShadingMode::Unlit:
            return render::FaceShading::Unlit;
        case ShadingMode::BlinnPhong:
            return render::FaceShading::BlinnPhong;
        case ShadingMode::CookTorrance:
            return render::FaceShading::CookTorrance;
        default:  // Default, Flat, Lambert, and Smooth (Lambert with smooth normals)
            return render::FaceShading::Lit;
    }
}

// Without a mode, a closed surface is drawn back faces first, which is exact for the convex hulls
// that are the common case, and anything else in slot order.
render::TransparencyOrder transparencyOrderOf(TransparencyMode mode, render::FaceCulling culling) {
    switch (mode) {
        case TransparencyMode::BackFront:
            return render::TransparencyOrder::BackThenFront;
        case TransparencyMode::Sorted:
            return render::TransparencyOrder::SortedTriangles;
        case TransparencyMode::DepthPeeling:
            return render::TransparencyOrder::DepthPeeling;
        default:
            return culling == render::FaceCulling::None ? render::TransparencyOrder::SlotOrder
                                                        : render::TransparencyOrder::BackThenFront;
    }
}

render::ElementStyle elementStyleOf(ElementStyle style) {
    switch (style) {
        case ElementStyle::Lines:
            return render::ElementStyle::Lines;
        case ElementStyle::Impostors:
            return render::ElementStyle::Impostors;
        default:  // Default, Billboards
            return render::ElementStyle::Billboards;
    }
}

render::RenderMeshStyle styleOf(const MeshProperties& properties) {
    render::RenderMeshStyle style;
    style.visible = properties.visible;
    style.showVertices = properties.renderMode & kRenderVertices;
    style.showEdges = properties.renderMode & kRenderEdges;
    style.showFaces = properties.renderMode & kRenderFaces;
    style.shading = shadingOf(properties.shading);
    style.smoothNormals = properties.shading == ShadingMode::Smooth;
    style.transparency = 1.0f - std::clamp(properties.opacity, 0.0f, 1.0f);
    style.edgeWidthPx = properties.defaultEdgeWidth;
    style.vertexSizePx = properties.defaultVertexSize;
    style.elements = elementStyleOf(properties.elementStyle);
    style.hiddenLines = properties.hiddenLines;
    style.readableOnly = properties.renderMode & kRenderReadable;
    glm::mat4 transform = glm::translate(glm::mat4(1.0f), glm::vec3(properties.worldPosition));
    style.worldFromLocal = glm::scale(transform, glm::vec3(properties.worldScale));
    return style;
}

}  // namespace

void SceneSync::setDefaultShading(ShadingMode mode) {
    _defaultShading = shadingOf(mode);
}

void SceneSync::setHighlights(std::map<MeshKey, ElementHighlight> highlights) {
    // A mesh whose highlight changes is read again in full.
    for (auto* side : {&_highlights, &highlights}) {
        for (const auto& [key, highlight] : *side) {
            const auto old = _highlights.find(key);
            const auto now = highlights.find(key);
            const bool same =
                old != _highlights.end() && now != highlights.end() && old->second == now->second;
            if (!same) {
                if (auto tracked = _tracked.find(key); tracked != _tracked.end()) {
                    _scene.destroyMesh(tracked->second.id);
                    _tracked.erase(tracked);
                }
            }
        }
    }
    _highlights = std::move(highlights);
    syncGhosts();
}

void SceneSync::syncGhosts() {
    for (render::RenderMeshId id : _ghostMeshes)
        _scene.destroyMesh(id);
    _ghostMeshes.clear();
    for (const auto& [key, highlight] : _highlights) {
        const Ghosts& g = highlight.ghosts;
        if (g.empty())
            continue;
        const render::RenderMeshId id{_nextRenderId++};
        _ghostMeshes.push_back(id);
        render::RenderMesh& mesh = _scene.mesh(id);
        // Every point, segment end and corner is a vertex of its own; only the points show.
        std::vector<glm::vec3> positions = g.points;
        positions.insert(positions.end(), g.segments.begin(), g.segments.end());
        positions.insert(positions.end(), g.triangles.begin(), g.triangles.end());
        mesh.resizeVertices(std::uint32_t(positions.size()));
        mesh.writeVertexPositions(0, positions);
        std::vector<render::Rgba8> colors(positions.size(), render::Rgba8{0, 0, 0, 0});
        std::fill(colors.begin(), colors.begin() + std::ptrdiff_t(g.points.size()), kGhostColor);
        mesh.writeVertexColors(0, colors);
        const std::vector<float> sizes(positions.size(), 6.0f);
        mesh.writeVertexSizes(0, sizes);
        const auto segmentsFrom = std::uint32_t(g.points.size());
        std::vector<glm::uvec2> edges;
        for (std::uint32_t i = 0; i + 1 < g.segments.size(); i += 2)
            edges.emplace_back(segmentsFrom + i, segmentsFrom + i + 1);
        mesh.resizeEdges(std::uint32_t(edges.size()), false);
        mesh.writeEdges(0, edges);
        mesh.writeEdgeColors(0, std::vector<render::Rgba8>(edges.size(), kGhostColor));
        const auto trianglesFrom = std::uint32_t(segmentsFrom + g.segments.size());
        std::vector<glm::uvec3> triangles;
        for (std::uint32_t i = 0; i + 2 < g.triangles.size(); i += 3)
            triangles.emplace_back(trianglesFrom + i, trianglesFrom + i + 1, trianglesFrom + i + 2);
        mesh.resizeTriangles(std::uint32_t(triangles.size()));
        mesh.writeTriangles(0, triangles);
        mesh.writeTriangleColors(0, std::vector<render::Rgba8>(triangles.size(), kGhostColor));
        mesh.style.transparency = kGhostTransparency;
        mesh.style.transparencyOrder = render::TransparencyOrder::SortedTriangles;
        const glm::mat4 at = glm::translate(glm::mat4(1.0f), glm::vec3(g.worldPosition));
        mesh.style.worldFromLocal = glm::scale(at, glm::vec3(g.worldScale));
    }
}

render::Rgba8 SceneSync::highlighted(const std::unordered_map<Slot, HighlightColor>* colors,
                                     Slot slot, render::Rgba8 color) {
    if (colors == nullptr) {
        return color;
    }
    const auto found = colors->find(slot);
    if (found == colors->end()) {
        return color;
    }
    return {found->second.r, found->second.g, found->second.b, color.a};
}

void SceneSync::invalidate() {
    _ghostMeshes.clear();  // the scene was emptied
    syncGhosts();
    _tracked.clear();
    _labels.clear();
    _elementLabels.invalidate();
    _labelBudget.used = 0;
}

const render::RenderMesh* SceneSync::renderMesh(MeshKey mesh) const {
    auto found = _tracked.find(mesh);
    return found == _tracked.end() ? nullptr : _scene.findMesh(found->second.id);
}

SceneSyncStats SceneSync::update(const World& world) {
    SceneSyncStats stats;
    // Meshes that left the world leave the scene.
    std::erase_if(_tracked, [&](const auto& entry) {
        if (world.mesh(entry.first) != nullptr) {
            return false;
        }
        _scene.destroyMesh(entry.second.id);
        ++stats.meshesDestroyed;
        return true;
    });
    for (const auto& [key, mesh] : world.meshes()) {
        auto found = _tracked.find(key);
        if (found == _tracked.end()) {
            found = _tracked.emplace(key, Tracked{render::RenderMeshId{_nextRenderId++}}).first;
            ++stats.meshesCreated;
        }
        syncMesh(*mesh, found->second, stats);
        render::RenderMeshStyle& style = _scene.mesh(found->second.id).style;
        style.tint = world.isSelected(EntityKey::mesh(key)) ? kSelectedMeshTint : glm::vec4(0.0f);
        if (mesh->properties().shading == ShadingMode::Default) {
            style.shading = _defaultShading;
        }
    }
    syncLabels(world);
    _elementLabels.sync(world, _scene, _labelBudget,
                        [this] { return render::RenderLabelId{_nextLabelId++}; });
    return stats;
}

void SceneSync::syncLabels(const World& world) {
    auto drop = [&](const TrackedLabel& tracked) {
        _scene.destroyLabel(tracked.id);
        _labelBudget.give(tracked.imageBytes);
    };
    std::erase_if(_labels, [&](const auto& entry) {
        if (world.texts().count(entry.first) != 0) {
            return false;
        }
        drop(entry.second);
        return true;
    });
    for (const auto& [key, text] : world.texts()) {
        auto found = _labels.find(key);
        if (found == _labels.end()) {
            found = _labels.emplace(key, TrackedLabel{render::RenderLabelId{_nextLabelId++}}).first;
        }
        TrackedLabel& tracked = found->second;
        if (tracked.revision == text->revision()) {
            continue;
        }
        tracked.revision = text->revision();
        drop(tracked);
        tracked.imageBytes = 0;
        const TextProperties& p = text->properties();
        auto image = p.visible && p.size > 0.0f ? labelImage(p.text) : std::nullopt;
        if (!image || !_labelBudget.take(image->pixels.size())) {
            continue;
        }
        tracked.imageBytes = image->pixels.size();
        render::RenderLabel label;
        label.image = std::move(*image);
        label.anchor = glm::vec3(p.worldPosition);
        label.height = p.size;
        label.color = p.color;
        _scene.setLabel(tracked.id, std::move(label));
    }
}

void SceneSync::syncMesh(const Mesh& mesh, Tracked& tracked, SceneSyncStats& stats) {
    const auto highlight = _highlights.find(mesh.key());
    _highlight = highlight == _highlights.end() ? nullptr : &highlight->second;
    if (tracked.revision != 0 && mesh.createdRevision() > tracked.revision) {
        // Destroyed and created again under the same key since the last update.
        _scene.destroyMesh(tracked.id);
        tracked = Tracked{render::RenderMeshId{_nextRenderId++}};
    }
    if (tracked.revision != 0 && mesh.revision() == tracked.revision) {
        return;
    }
    const std::uint64_t since = tracked.revision;
    const MeshChanges changes = mesh.changesSince(since);
    render::RenderMesh& target = _scene.mesh(tracked.id);
    const MeshGraph& graph = mesh.graph();
    const MeshProperties& properties = mesh.properties();
    if (since == 0 || changes.full || changes.topology || !changes.vertices.empty())
        tracked.typicalEdgeLength = float(graph.typicalEdgeLength());
    target.style = styleOf(properties);
    target.style.typicalEdgeLength = tracked.typicalEdgeLength;
    target.style.culling = cullingOf(graph);
    target.style.transparencyOrder =
        transparencyOrderOf(properties.transparency, target.style.culling);

    // New default colors or sizes change every element that has none of its own.
    const bool defaultsChanged = properties.defaultVertexColor != tracked.vertexColor ||
                                 properties.defaultEdgeColor != tracked.edgeColor ||
                                 properties.defaultFaceColor != tracked.faceColor ||
                                 properties.defaultVertexSize != tracked.vertexSize ||
                                 properties.defaultEdgeWidth != tracked.edgeWidth;
    tracked.vertexColor = properties.defaultVertexColor;
    tracked.edgeColor = properties.defaultEdgeColor;
    tracked.faceColor = properties.defaultFaceColor;
    tracked.vertexSize = properties.defaultVertexSize;
    tracked.edgeWidth = properties.defaultEdgeWidth;

    const bool full = since == 0 || changes.full;
    const bool wantEdges = properties.renderMode & kRenderEdges;
    const bool wantVertexAttributes = properties.renderMode & kRenderVertices;
    // Edge widths live on the GPU once an edge of the mesh has its own (the world keeps
    // them from then on); until then the style's width is every edge's.
    const bool wantEdgeWidths = wantEdges && !graph.edgeSizes().empty();
    const bool edgesFull =
        wantEdges && (full || !tracked.edgesSynced || wantEdgeWidths != tracked.edgeWidthsSynced);
    const bool vertexAttributesFull =
        wantVertexAttributes && (full || !tracked.vertexAttributesSynced);
    if (full || changes.topology || wantEdges != tracked.edgesSynced ||
        wantEdgeWidths != tracked.edgeWidthsSynced ||
        wantVertexAttributes != tracked.vertexAttributesSynced) {
        target.resizeVertices(graph.vertexSlotCount(), wantVertexAttributes);
        target.resizeEdges(wantEdges ? graph.edgeSlotCount() : 0, wantEdgeWidths);
        target.resizeTriangles(graph.triangleCount());
    }
    tracked.edgesSynced = wantEdges;
    tracked.edgeWidthsSynced = wantEdgeWidths;
    tracked.vertexAttributesSynced = wantVertexAttributes;
    const std::uint8_t vertexMask =
        wantVertexAttributes ? kAllBits : std::uint8_t(kChangedPosition);
    if (full) {
        target.clearPositionBounds();
        writeVertices(mesh, target, 0, graph.vertexSlotCount(), vertexMask);
        writeTriangles(mesh, target, 0, graph.triangleCount(), kAllBits);
        ++stats.meshesFullyRead;
    } else {
        for (const SlotRange& range : changes.vertices) {
            writeVertices(mesh, target, range.begin, range.end, changes.vertexBits & vertexMask);
        }
        if (wantEdges && !edgesFull) {
            for (const SlotRange& range : changes.edges) {
                writeEdges(mesh, target, range.begin, range.end, changes.edgeBits);
            }
        }
        for (const SlotRange& range : changes.triangles) {
            writeTriangles(mesh, target, range.begin, range.end, changes.triangleBits);
        }
        if (vertexAttributesFull || (defaultsChanged && wantVertexAttributes)) {
            writeVertices(mesh, target, 0, graph.vertexSlotCount(), kColorBits | kChangedSize);
        }
        if (defaultsChanged) {
            if (wantEdges && !edgesFull) {
                writeEdges(mesh, target, 0, graph.edgeSlotCount(), kColorBits | kChangedSize);
            }
            writeTriangles(mesh, target, 0, graph.triangleCount(), kColorBits);
        }
        ++stats.meshesUpdated;
    }
    if (edgesFull) {
        writeEdges(mesh, target, 0, graph.edgeSlotCount(), kAllBits);
    }
    tracked.revision = changes.revision;
    tracked.createdRevision = mesh.createdRevision();
}

void SceneSync::writeVertices(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                              std::uint32_t end, std::uint8_t bits) {
    for (std::uint32_t first = begin; first < end; first += std::min(kChunk, end - first)) {
        writeVerticesChunk(mesh, target, first, first + std::min(kChunk, end - first), bits);
    }
}

void SceneSync::writeVerticesChunk(const Mesh& mesh, render::RenderMesh& target,
                                   std::uint32_t begin, std::uint32_t end, std::uint8_t bits) {
    const MeshGraph& graph = mesh.graph();
    end = std::min(end, graph.vertexSlotCount());
    if (begin >= end) {
        return;
    }
    const std::size_t count = end - begin;
    const auto states = graph.vertexStates();
    if (bits & kChangedPosition) {
        const auto positions = graph.positions();
        _positions.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const std::size_t slot = begin + i;
            _positions[i] =
                glm::vec3(positions[slot * 3], positions[slot * 3 + 1], positions[slot * 3 + 2]);
        }
        target.writeVertexPositions(begin, _positions);
    }
    if (bits & kColorBits) {
        const render::Rgba8 fallback = toRgba8(mesh.properties().defaultVertexColor);
        const auto colors = graph.vertexColors();
        _colors.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t slot = begin + std::uint32_t(i);
            render::Rgba8 color = elementColor(colors, states[slot], slot, fallback);
            if (states[slot] & kStateSelected) {
                color = kSelectedColor;
            }
            _colors[i] =
                shown(highlighted(_highlight ? &_highlight->vertices : nullptr, slot, color),
                      states[slot]);
        }
        target.writeVertexColors(begin, _colors);
    }
    if (bits & (kChangedSize | kChangedState)) {
        // A vertex's size is the diameter of its disc or sphere, as the renderer wants.
        resolveSizes(graph.vertexSizes(), states, begin, count,
                     mesh.properties().defaultVertexSize);
        target.writeVertexSizes(begin, _sizes);
    }
}

void SceneSync::writeEdges(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                           std::uint32_t end, std::uint8_t bits) {
    for (std::uint32_t first = begin; first < end; first += std::min(kChunk, end - first)) {
        writeEdgesChunk(mesh, target, first, first + std::min(kChunk, end - first), bits);
    }
}

void SceneSync::writeEdgesChunk(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                                std::uint32_t end, std::uint8_t bits) {
    const MeshGraph& graph = mesh.graph();
    end = std::min(end, graph.edgeSlotCount());
    if (begin >= end) {
        return;
    }
    const std::size_t count = end - begin;
    if (bits & kChangedPosition) {
        const auto endpoints = graph.edgeEndpoints();
        _edges.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const std::size_t slot = begin + i;
            _edges[i] = glm::uvec2(endpoints[slot * 2], endpoints[slot * 2 + 1]);
        }
        target.writeEdges(begin, _edges);
    }
    if (bits & kColorBits) {
        const render::Rgba8 fallback = toRgba8(mesh.properties().defaultEdgeColor);
        const auto states = graph.edgeStates();
        const auto colors = graph.edgeColors();
        _colors.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t slot = begin + std::uint32_t(i);
            _colors[i] = shown(highlighted(_highlight ? &_highlight->edges : nullptr, slot,
                                           elementColor(colors, states[slot], slot, fallback)),
                               states[slot]);
        }
        target.writeEdgeColors(begin, _colors);
    }
    if ((bits & (kChangedSize | kChangedState)) && target.hasEdgeWidths()) {
        resolveSizes(graph.edgeSizes(), graph.edgeStates(), begin, count,
                     mesh.properties().defaultEdgeWidth);
        target.writeEdgeWidths(begin, _sizes);
    }
}

void SceneSync::resolveSizes(std::span<const float> sizes, std::span<const std::uint8_t> states,
                             std::uint32_t begin, std::size_t count, float fallback) {
    _sizes.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t slot = begin + std::uint32_t(i);
        const bool own = (states[slot] & kStateOwnSize) && slot < sizes.size();
        _sizes[i] = own ? sizes[slot] : fallback;
    }
}

void SceneSync::writeTriangles(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                               std::uint32_t end, std::uint8_t bits) {
    for (std::uint32_t first = begin; first < end; first += std::min(kChunk, end - first)) {
        writeTrianglesChunk(mesh, target, first, first + std::min(kChunk, end - first), bits);
    }
}

void SceneSync::writeTrianglesChunk(const Mesh& mesh, render::RenderMesh& target,
                                    std::uint32_t begin, std::uint32_t end, std::uint8_t bits) {
    const MeshGraph& graph = mesh.graph();
    end = std::min(end, graph.triangleCount());
    if (begin >= end) {
        return;
    }
    const std::size_t count = end - begin;
    if (bits & kChangedPosition) {
        const auto corners = graph.triangles();
        _triangles.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const std::size_t t = begin + i;
            _triangles[i] = glm::uvec3(corners[t * 3], corners[t * 3 + 1], corners[t * 3 + 2]);
        }
        target.writeTriangles(begin, _triangles);
    }
    if (bits & kColorBits) {
        // A triangle shows its face's color and visibility; dead triangles are hidden.
        const render::Rgba8 fallback = toRgba8(mesh.properties().defaultFaceColor);
        const auto faces = graph.triangleFaces();
        const auto states = graph.faceStates();
        const auto colors = graph.faceColors();
        _colors.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t face = faces[begin + i];
            if (face == kNoSlot || face >= states.size()) {
                _colors[i] = {0, 0, 0, 0};
                continue;
            }
            _colors[i] = shown(highlighted(_highlight ? &_highlight->faces : nullptr, face,
                                           elementColor(colors, states[face], face, fallback)),
                               states[face]);
        }
        target.writeTriangleColors(begin, _colors);
    }
}

input::Bounds SceneSync::worldBounds(const World& world) {
    input::Bounds bounds;
    for (const auto& [key, mesh] : world.meshes()) {
        const MeshProperties& properties = mesh->properties();
        if (!properties.visible) {
            continue;
        }
        const MeshGraph& graph = mesh->graph();
        const auto positions = graph.positions();
        const auto states = graph.vertexStates();
        for (std::uint32_t slot = 0; slot < graph.vertexSlotCount(); ++slot) {
            if (!(states[slot] & kStateAlive)) {
                continue;
            }
            const glm::dvec3 local(positions[slot * 3], positions[slot * 3 + 1],
                                   positions[slot * 3 + 2]);
            bounds.add(glm::vec3(local * properties.worldScale + properties.worldPosition));
        }
    }
    return bounds;
}

}  // namespace nb::viewer::scene
