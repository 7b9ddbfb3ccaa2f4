#include "viewer/scene/element_labels.h"

#include <algorithm>
#include <array>

#include "viewer/scene/label_image.h"

namespace nb::viewer::scene {

namespace {

constexpr std::array<ElementKind, 3> kKinds{ElementKind::Vertex, ElementKind::Edge,
                                            ElementKind::Face};

bool hasLabels(const MeshGraph& graph) {
    return std::any_of(kKinds.begin(), kKinds.end(),
                       [&](ElementKind kind) { return graph.labelCount(kind) > 0; });
}

std::uint32_t slotCount(const MeshGraph& graph, ElementKind kind) {
    switch (kind) {
        case ElementKind::Vertex:
            return graph.vertexSlotCount();
        case ElementKind::Edge:
            return graph.edgeSlotCount();
        case ElementKind::Face:
            return graph.faceSlotCount();
    }
    return 0;
}

std::span<const std::uint8_t> statesOf(const MeshGraph& graph, ElementKind kind) {
    switch (kind) {
        case ElementKind::Vertex:
            return graph.vertexStates();
        case ElementKind::Edge:
            return graph.edgeStates();
        case ElementKind::Face:
            return graph.faceStates();
    }
    return {};
}

}  // namespace

void ElementLabels::drop(Entry& entry, render::RenderScene& scene, LabelBudget& budget) {
    if (entry.id.value != 0) {
        scene.destroyLabel(entry.id);
        budget.give(entry.imageBytes);
        entry.id = {};
        entry.imageBytes = 0;
    }
}

std::size_t ElementLabels::drawnCount() const {
    std::size_t count = 0;
    for (const auto& [key, labels] : _meshes) {
        count += std::size_t(std::count_if(labels.entries.begin(), labels.entries.end(),
                                           [](const Entry& e) { return e.id.value != 0; }));
    }
    return count;
}

void ElementLabels::sync(const World& world, render::RenderScene& scene, LabelBudget& budget,
                         const NewLabelId& newId) {
    for (auto it = _meshes.begin(); it != _meshes.end();) {
        const Mesh* mesh = world.mesh(it->first);
        if (mesh != nullptr && mesh->createdRevision() <= it->second.createdRevision) {
            ++it;
            continue;
        }
        for (Entry& e : it->second.entries) {  // gone, or destroyed and created again
            drop(e, scene, budget);
        }
        it = _meshes.erase(it);
    }
    for (const auto& [key, mesh] : world.meshes()) {
        auto found = _meshes.find(key);
        if (found == _meshes.end()) {
            if (!hasLabels(mesh->graph())) {
                continue;
            }
            found = _meshes.emplace(key, MeshLabels{}).first;
            found->second.createdRevision = mesh->createdRevision();
        }
        MeshLabels& labels = found->second;
        if (labels.revision == mesh->revision()) {
            continue;
        }
        const MeshChanges changes = mesh->changesSince(labels.revision);
        const std::uint8_t bits = changes.vertexBits | changes.edgeBits | changes.triangleBits;
        if (labels.revision == 0 || changes.full || changes.topology || (bits & kChangedLabel)) {
            readTexts(*mesh, labels, scene, budget, newId);
        }
        place(*mesh, labels, scene);
        labels.revision = mesh->revision();
    }
}

// Builds the entries again from the graph's labels, keeping the images of texts that
// stayed the same on the same element.
void ElementLabels::readTexts(const Mesh& mesh, MeshLabels& labels, render::RenderScene& scene,
                              LabelBudget& budget, const NewLabelId& newId) {
    const MeshGraph& graph = mesh.graph();
    std::vector<Entry> previous = std::move(labels.entries);
    labels.entries.clear();
    auto old = previous.begin();
    for (ElementKind kind : kKinds) {
        if (graph.labelCount(kind) == 0) {
            continue;
        }
        const auto states = statesOf(graph, kind);
        const std::uint32_t count = slotCount(graph, kind);
        for (Slot slot = 0; slot < count; ++slot) {
            const std::string_view text = graph.label(kind, slot);
            if (text.empty() || !(states[slot] & kStateAlive)) {
                continue;
            }
            auto before = [&](const Entry& e) {
                return e.kind < kind || (e.kind == kind && e.slot < slot);
            };
            while (old != previous.end() && before(*old)) {
                drop(*old++, scene, budget);
            }
            if (old != previous.end() && old->kind == kind && old->slot == slot &&
                old->text == text && old->id.value != 0) {
                labels.entries.push_back(std::move(*old++));
                continue;
            }
            Entry entry{kind, slot, std::string(text), {}, 0};
            if (auto image = labelImage(entry.text, kElementLabelPixelHeight, true);
                image && budget.take(image->pixels.size())) {
                entry.id = newId();
                entry.imageBytes = image->pixels.size();
                render::RenderLabel label;
                label.heightPx = kElementLabelDrawnHeight;
                const float widthPx =
                    kElementLabelDrawnHeight * float(image->width) / float(image->height);
                label.offsetPx = kind == ElementKind::Vertex
                                     ? kVertexOffsetPx
                                     : glm::vec2(-0.5f * widthPx, -0.5f * kElementLabelDrawnHeight);
                label.color = kColor;
                label.haloColor = kHaloColor;
                label.image = std::move(*image);
                scene.setLabel(entry.id, std::move(label));
            }
            labels.entries.push_back(std::move(entry));
        }
    }
    while (old != previous.end()) {
        drop(*old++, scene, budget);
    }
}

void ElementLabels::place(const Mesh& mesh, MeshLabels& labels, render::RenderScene& scene) {
    const MeshGraph& graph = mesh.graph();
    const MeshProperties& properties = mesh.properties();
    const bool meshShown = properties.visible && properties.renderMode != 0;
    const auto endpoints = graph.edgeEndpoints();
    for (const Entry& entry : labels.entries) {
        if (entry.id.value == 0) {
            continue;
        }
        glm::dvec3 local{0.0};
        switch (entry.kind) {
            case ElementKind::Vertex:
                local = graph.position(entry.slot);
                break;
            case ElementKind::Edge:
                local = 0.5 * (graph.position(endpoints[2 * entry.slot]) +
                               graph.position(endpoints[2 * entry.slot + 1]));
                break;
            case ElementKind::Face:
                graph.faceCycle(entry.slot, _cycle);
                for (Slot v : _cycle) {
                    local += graph.position(v);
                }
                local /= double(std::max<std::size_t>(1, _cycle.size()));
                break;
        }
        const bool elementShown = statesOf(graph, entry.kind)[entry.slot] & kStateVisible;
        const glm::dvec3 world = local * properties.worldScale + properties.worldPosition;
        scene.placeLabel(entry.id, glm::vec3(world), meshShown && elementShown);
    }
}

}  // namespace nb::viewer::scene
