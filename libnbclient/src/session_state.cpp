// detail::SessionState: the re-send snapshot and the mirror updates that are not diffs.
#include "session_state.h"

#include "graph_access.h"
#include "graph_delta.h"
#include "graph_encoder.h"

namespace nb::detail {

Result<std::vector<std::string>> prepareMeshUpdate(MeshRecord& record, std::uint32_t mesh,
                                                   Graph& graph, std::size_t maxFrameBytes) {
    auto prepared = beginMeshUpdate(record, mesh, graph, maxFrameBytes);
    if (!prepared)
        return prepared.error();
    if (prepared.value().mirrorCopyPending)
        record.mirror = graph;
    return std::move(prepared.value().chunks);
}

Result<PreparedMeshUpdate> beginMeshUpdate(MeshRecord& record, std::uint32_t mesh, Graph& graph,
                                           std::size_t maxFrameBytes, bool denseMoves) {
    using A = GraphAccess;
    const Graph& mirror = record.mirror;
    bool mirrorEmpty =
        mirror.vertexCount() == 0 && mirror.edgeCount() == 0 && mirror.faceCount() == 0;
    GraphDelta delta;
    if (!record.graphSent || mirrorEmpty || A::resetPending(graph)) {
        delta = fullDelta(graph);
        if (!record.graphSent && graph.vertexCount() == 0)
            delta.reset = false;
    } else if (record.sourceUid == A::uid(graph) && record.sourceEpoch == A::epoch(graph)) {
        delta = deltaFromJournal(graph);
    } else {
        delta = deltaByComparison(mirror, graph);
    }
    if (auto ok = validateDelta(graph, delta); !ok)
        return ok.error();
    PreparedMeshUpdate prepared;
    std::vector<std::string>& chunks = prepared.chunks;
    if (!delta.empty()) {
        chunks = encodeGraphDelta(graph, delta, mesh, record.nextUpdate, kGraphChunkTargetBytes,
                                  denseMoves);
        for (const auto& chunk : chunks) {
            if (chunk.size() + kFrameHeaderBytes > maxFrameBytes) {
                return Error{ErrorCode::FrameTooLarge,
                             "a graph update chunk of mesh " + std::to_string(mesh) + " would be " +
                                 std::to_string(chunk.size() + kFrameHeaderBytes) +
                                 " bytes, over the frame limit of " +
                                 std::to_string(maxFrameBytes) + " bytes; nothing was sent",
                             {},
                             0};
            }
        }
        ++record.nextUpdate;
        if (delta.reset) {
            prepared.mirrorCopyPending = true;
        } else {
            applyDelta(record.mirror, graph, delta);
        }
        record.graphSent = true;
    }
    A::consumeChanges(graph);
    record.sourceUid = A::uid(graph);
    record.sourceEpoch = A::epoch(graph);
    return prepared;
}

std::vector<std::string> SessionState::encodeAll() {
    std::vector<std::string> frames;
    for (auto& [id, op] : operators) {
        frames.push_back(encodeRegisterOperator(id, op.spec));
        if (op.panel)
            frames.push_back(encodeDefinePanel(id, *op.panel));
    }
    for (auto& [id, mesh] : meshes) {
        frames.push_back(encodeCreateMesh(id, mesh.properties));
        if (mesh.graphSent) {
            auto chunks =
                encodeGraphDelta(mesh.mirror, fullDelta(mesh.mirror), id, mesh.nextUpdate++);
            for (auto& chunk : chunks)
                frames.push_back(std::move(chunk));
        }
        if (mesh.vertexEditor) {
            frames.push_back(encodeEnableVertexEditor(id, 0, true, mesh.vertexEditorAxes,
                                                      mesh.vertexEditorEditModeOnly));
        }
    }
    for (auto& [id, text] : texts)
        frames.push_back(encodeCreateText(id, text));
    return frames;
}

void SessionState::applyTransformation(std::uint32_t meshId) {
    MeshRecord& mesh = meshes.at(meshId);
    Vec3 offset = mesh.properties.worldPosition.value_or(Vec3{0, 0, 0});
    Vec3 scale = mesh.properties.worldScale.value_or(Vec3{1, 1, 1});
    Graph& g = mesh.mirror;
    bool exactNeeded = false;
    for (VertexId v : g.vertices())
        exactNeeded = exactNeeded || g.hasExactPosition(v);
    std::optional<ExactPoint3> exactOffset, exactScale;
    if (exactNeeded) {
        // Doubles are exact rationals, so the baked exact positions stay exact.
        exactOffset = ExactPoint3{Rational::fromDouble(offset.x).value(),
                                  Rational::fromDouble(offset.y).value(),
                                  Rational::fromDouble(offset.z).value()};
        exactScale = ExactPoint3{Rational::fromDouble(scale.x).value(),
                                 Rational::fromDouble(scale.y).value(),
                                 Rational::fromDouble(scale.z).value()};
    }
    for (VertexId v : g.vertices()) {
        if (auto e = g.exactPosition(v)) {
            g.setPosition(v, ExactPoint3{e->x * exactScale->x + exactOffset->x,
                                         e->y * exactScale->y + exactOffset->y,
                                         e->z * exactScale->z + exactOffset->z});
        } else {
            Vec3 p = g.position(v);
            g.setPosition(v, Vec3{p.x * scale.x + offset.x, p.y * scale.y + offset.y,
                                  p.z * scale.z + offset.z});
        }
    }
    GraphAccess::consumeChanges(g);
    mesh.properties.worldPosition = Vec3{0, 0, 0};
    mesh.properties.worldScale = Vec3{1, 1, 1};
    // The user's graph no longer matches the mirror's journal baseline.
    mesh.sourceUid = 0;
}

void SessionState::applyAnimationTargets(const Animation& animation) {
    for (const AnimationTrack& t : animation.tracks()) {
        if (t.owner != 0)
            continue;
        auto it = meshes.find(t.mesh.value());
        if (it == meshes.end())
            continue;
        Graph& g = it->second.mirror;
        for (std::size_t i = 0; i < t.ids.size(); ++i) {
            std::uint32_t id = t.ids[i];
            const double* v = t.targets.data();
            switch (t.property) {
                case AnimatedProperty::Position:
                    if (t.kind == ElementKind::Vertex && g.contains(VertexId{id})) {
                        g.setPosition(VertexId{id}, Vec3{v[3 * i], v[3 * i + 1], v[3 * i + 2]});
                    }
                    break;
                case AnimatedProperty::Color: {
                    Color c{static_cast<float>(v[4 * i]), static_cast<float>(v[4 * i + 1]),
                            static_cast<float>(v[4 * i + 2]), static_cast<float>(v[4 * i + 3])};
                    if (t.kind == ElementKind::Vertex && g.contains(VertexId{id}))
                        g.setColor(VertexId{id}, c);
                    if (t.kind == ElementKind::Edge && g.contains(EdgeId{id}))
                        g.setColor(EdgeId{id}, c);
                    if (t.kind == ElementKind::Face && g.contains(FaceId{id}))
                        g.setColor(FaceId{id}, c);
                    break;
                }
                case AnimatedProperty::Size:
                    if (t.kind == ElementKind::Vertex && g.contains(VertexId{id})) {
                        g.setSize(VertexId{id}, static_cast<float>(v[i]));
                    }
                    if (t.kind == ElementKind::Edge && g.contains(EdgeId{id})) {
                        g.setSize(EdgeId{id}, static_cast<float>(v[i]));
                    }
                    break;
            }
        }
        GraphAccess::consumeChanges(g);
    }
}

namespace {

WidgetSpec* findWidget(WidgetSpec& w, std::uint32_t id) {
    if (w.id.value() == id)
        return &w;
    if (auto* box = std::get_if<BoxSpec>(&w.kind)) {
        for (WidgetSpec& child : box->children) {
            if (WidgetSpec* found = findWidget(child, id))
                return found;
        }
    }
    return nullptr;
}

}  // namespace

void SessionState::applyWidgetValue(std::uint32_t op, std::uint32_t widget,
                                    const WidgetUpdate& update) {
    auto it = operators.find(op);
    if (it == operators.end() || !it->second.panel)
        return;
    WidgetSpec* w = findWidget(*it->second.panel, widget);
    if (!w)
        return;
    if (update.disabled)
        w->disabled = *update.disabled;
    std::visit(
        [&](auto& kind) {
            using T = std::decay_t<decltype(kind)>;
            if constexpr (std::is_same_v<T, CheckboxSpec>) {
                if (auto* b = std::get_if<bool>(&update.value))
                    kind.checked = *b;
            } else if constexpr (std::is_same_v<T, SpinBoxSpec> || std::is_same_v<T, SliderSpec>) {
                if (auto* d = std::get_if<double>(&update.value))
                    kind.value = *d;
                if (update.minimum)
                    kind.minimum = *update.minimum;
                if (update.maximum)
                    kind.maximum = *update.maximum;
            } else if constexpr (std::is_same_v<T, ComboBoxSpec>) {
                if (!update.items.empty())
                    kind.items = update.items;
                if (auto* i = std::get_if<std::uint32_t>(&update.value))
                    kind.current = *i;
            } else if constexpr (std::is_same_v<T, LabelSpec>) {
                if (auto* s = std::get_if<std::string>(&update.value))
                    kind.text = *s;
            } else if constexpr (std::is_same_v<T, FilePathSpec>) {
                if (auto* s = std::get_if<std::string>(&update.value))
                    kind.path = *s;
            }
        },
        w->kind);
}

}  // namespace nb::detail
