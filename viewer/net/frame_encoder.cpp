#include "viewer/net/frame_encoder.h"

#include <algorithm>
#include <set>

#include <google/protobuf/arena.h>

#include "nubuck/v1/envelope.pb.h"
#include "viewer/net/wire_enums.h"
#include "viewer/net/wire_world.h"

namespace nb::viewer::net {

namespace pb = nubuck::v1;

namespace wire_out {

void setVec3(pb::Vec3* out, const glm::dvec3& v) {
    out->set_x(v.x);
    out->set_y(v.y);
    out->set_z(v.z);
}

void setColor(pb::Color* out, const glm::vec4& c) {
    out->set_r(c.r);
    out->set_g(c.g);
    out->set_b(c.b);
    out->set_a(c.a);
}

void encodeMeshProperties(const MeshProperties& p, pb::MeshProperties* out) {
    out->set_name(p.name);
    out->set_render_mode(p.renderMode);
    out->set_shading(pb::ShadingMode(int(p.shading)));
    out->set_transparency_mode(pb::TransparencyMode(int(p.transparency)));
    out->set_opacity(p.opacity);
    out->set_visible(p.visible);
    setVec3(out->mutable_world_position(), p.worldPosition);
    setVec3(out->mutable_world_scale(), p.worldScale);
    setColor(out->mutable_default_vertex_color(), p.defaultVertexColor);
    setColor(out->mutable_default_edge_color(), p.defaultEdgeColor);
    setColor(out->mutable_default_face_color(), p.defaultFaceColor);
    out->set_default_vertex_size(p.defaultVertexSize);
    out->set_default_edge_width(p.defaultEdgeWidth);
    out->set_element_style(pb::ElementStyle(int(p.elementStyle)));
    out->set_hidden_lines(p.hiddenLines);
}

void encodeTextProperties(const TextProperties& p, pb::TextProperties* out) {
    out->set_text(p.text);
    setVec3(out->mutable_world_position(), p.worldPosition);
    setColor(out->mutable_color(), p.color);
    out->set_size(p.size);
    out->set_visible(p.visible);
}

std::vector<std::pair<std::uint32_t, Slot>> aliveById(std::span<const std::uint32_t> ids,
                                                      std::span<const std::uint8_t> states) {
    std::vector<std::pair<std::uint32_t, Slot>> order;
    for (Slot s = 0; s < ids.size(); ++s) {
        if (states[s] & kStateAlive)
            order.emplace_back(ids[s], s);
    }
    if (!std::is_sorted(order.begin(), order.end()))
        std::sort(order.begin(), order.end());
    return order;
}

// Per-element attributes of one kind, as the attribute blocks of a GraphDiff.
void encodeAttributes(ElementKind kind, const std::vector<std::pair<std::uint32_t, Slot>>& order,
                      std::span<const std::uint8_t> states, std::span<const std::uint32_t> colors,
                      std::span<const float> sizes, const MeshGraph& g, pb::GraphDiff* out) {
    pb::ColorAttribute* color = nullptr;
    pb::SizeAttribute* size = nullptr;
    pb::FlagAttribute* visible = nullptr;
    pb::FlagAttribute* masked = nullptr;
    pb::LabelAttribute* label = nullptr;
    for (auto [id, s] : order) {
        const std::uint8_t state = states[s];
        if (state & kStateOwnColor) {
            if (!color) {
                color = out->add_colors();
                color->set_kind(wire::toWire(kind));
            }
            color->add_ids(id);
            color->add_rgba(colors[s]);
        }
        if (state & kStateOwnSize) {
            if (!size) {
                size = out->add_sizes();
                size->set_kind(wire::toWire(kind));
            }
            size->add_ids(id);
            size->add_values(sizes[s]);
        }
        if (!(state & kStateVisible)) {
            if (!visible) {
                visible = out->add_flags();
                visible->set_kind(wire::toWire(kind));
                visible->set_flag(pb::ELEMENT_FLAG_VISIBLE);
            }
            visible->add_cleared_ids(id);
        }
        if (state & kStateMasked) {
            if (!masked) {
                masked = out->add_flags();
                masked->set_kind(wire::toWire(kind));
                masked->set_flag(pb::ELEMENT_FLAG_MASKED);
            }
            masked->add_set_ids(id);
        }
        const std::string_view text = g.label(kind, s);
        if (!text.empty()) {
            if (!label) {
                label = out->add_labels();
                label->set_kind(wire::toWire(kind));
            }
            label->add_ids(id);
            label->add_labels(std::string(text));
        }
    }
}

// The complete graph as a reset diff: every edge explicit (so no implicit-edge ids are
// needed), elements in id order, exact text for every vertex when the mesh has any
// (empty for the vertices without).
void encodeGraph(const MeshGraph& g, pb::GraphDiff* out) {
    out->set_reset(true);
    const auto vIds = g.vertexIds();
    const auto positions = g.positions();
    const auto vertices = aliveById(vIds, g.vertexStates());
    pb::VertexBlock* vb = out->mutable_added_vertices();
    // Ids as first_id when they are consecutive (the common case), positions written in
    // place: a snapshot of a large point set is mostly this block.
    const bool consecutive =
        !vertices.empty() && vertices.back().first - vertices.front().first == vertices.size() - 1;
    if (consecutive) {
        vb->set_first_id(vertices.front().first);
    } else {
        vb->mutable_ids()->Reserve(int(vertices.size()));
        std::uint32_t* ids = vb->mutable_ids()->AddNAlreadyReserved(int(vertices.size()));
        for (std::size_t i = 0; i < vertices.size(); ++i)
            ids[i] = vertices[i].first;
    }
    vb->mutable_positions()->Reserve(int(vertices.size() * 3));
    double* xyz = vb->mutable_positions()->AddNAlreadyReserved(int(vertices.size() * 3));
    for (auto [id, s] : vertices) {
        for (int k = 0; k < 3; ++k)
            *xyz++ = positions[3 * std::size_t(s) + k];
    }
    for (std::size_t i = 0; g.hasExact() && i < vertices.size(); ++i) {
        std::string_view text = g.exact(vertices[i].second);
        if (text.empty()) {
            // PROTOCOL.md: three empty texts = this vertex has no exact coordinates.
            for (int k = 0; k < 3; ++k)
                vb->add_exact();
        } else {
            for (int k = 0; k < 3; ++k) {
                const std::size_t end = k < 2 ? text.find('\n') : text.size();
                vb->add_exact()->set_value(std::string(text.substr(0, end)));
                if (k < 2)
                    text.remove_prefix(end + 1);
            }
        }
    }
    const auto endpoints = g.edgeEndpoints();
    const auto edges = aliveById(g.edgeIds(), g.edgeStates());
    pb::EdgeBlock* eb = out->mutable_added_edges();
    for (auto [id, s] : edges) {
        eb->add_ids(id);
        eb->add_endpoints(vIds[endpoints[2 * std::size_t(s)]]);
        eb->add_endpoints(vIds[endpoints[2 * std::size_t(s) + 1]]);
    }
    const auto faces = aliveById(g.faceIds(), g.faceStates());
    pb::FaceBlock* fb = out->mutable_added_faces();
    std::vector<Slot> cycle;
    bool uniform = true;
    std::size_t firstSize = 0;
    for (auto [id, s] : faces) {
        fb->add_ids(id);
        g.faceCycle(s, cycle);
        if (firstSize == 0)
            firstSize = cycle.size();
        uniform = uniform && cycle.size() == firstSize;
        fb->add_sizes(std::uint32_t(cycle.size()));
        for (Slot v : cycle)
            fb->add_vertex_ids(vIds[v]);
    }
    if (uniform && firstSize > 0) {
        fb->clear_sizes();
        fb->set_uniform_size(std::uint32_t(firstSize));
    }
    encodeAttributes(ElementKind::Vertex, vertices, g.vertexStates(), g.vertexColors(),
                     g.vertexSizes(), g, out);
    encodeAttributes(ElementKind::Edge, edges, g.edgeStates(), g.edgeColors(), g.edgeSizes(), g,
                     out);
    encodeAttributes(ElementKind::Face, faces, g.faceStates(), g.faceColors(), {}, g, out);
}

void encodeSelection(const World& world, pb::Selection* out) {
    const Selection selection = world.selection();
    for (const EntityKey& e : selection.entities) {
        pb::EntityRef* ref = out->add_entities();
        ref->set_kind(wire::toWire(e.kind));
        ref->set_id(e.id);
        out->add_owners(e.owner.value);
    }
    for (const SelectedVertices& v : selection.vertices) {
        pb::SelectedVertices* sv = out->add_vertices();
        sv->set_mesh(v.mesh.id);
        sv->set_owner(v.mesh.owner.value);
        for (VertexId id : v.vertices)
            sv->add_vertex_ids(id.value);
    }
}

void encodeSnapshot(const World& world, const std::vector<EntityKey>& entities, pb::Snapshot* s) {
    const std::set<EntityKey> wanted(entities.begin(), entities.end());
    for (const auto& [key, mesh] : world.meshes()) {
        if (!wanted.empty() && !wanted.count(EntityKey::mesh(key)))
            continue;
        pb::MeshSnapshot* m = s->add_meshes();
        m->set_mesh(key.id);
        m->set_owner(key.owner.value);
        m->set_owner_connected(world.isClientConnected(key.owner));
        encodeMeshProperties(mesh->properties(), m->mutable_properties());
        m->mutable_graph()->set_mesh(key.id);
        m->mutable_graph()->set_owner(key.owner.value);
        encodeGraph(mesh->graph(), m->mutable_graph());
    }
    for (const auto& [key, text] : world.texts()) {
        if (!wanted.empty() && !wanted.count(EntityKey::text(key)))
            continue;
        pb::TextSnapshot* t = s->add_texts();
        t->set_text(key.id);
        t->set_owner(key.owner.value);
        t->set_owner_connected(world.isClientConnected(key.owner));
        encodeTextProperties(text->properties(), t->mutable_properties());
    }
    s->set_world_hash(world.hash());
}

void encodeWidgetValue(const WidgetValue& value, pb::WidgetValue* out) {
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, bool>)
                out->set_checked(v);
            else if constexpr (std::is_same_v<T, double>)
                out->set_number(v);
            else if constexpr (std::is_same_v<T, std::uint32_t>)
                out->set_index(v);
            else if constexpr (std::is_same_v<T, std::string>)
                out->set_text(v);
        },
        value);
}

// Stamps `envelope` with the header and makes it the reply to `query`.
pb::QueryReply* startReply(pb::Envelope& envelope, OutgoingHeader header, std::uint32_t query) {
    envelope.set_session(header.session);
    envelope.set_seq(header.seq);
    pb::QueryReply* r = envelope.mutable_query_reply();
    r->set_query(query);
    return r;
}

}  // namespace wire_out

using namespace wire_out;

class FrameEncoder::Impl {
public:
    pb::Envelope envelope;

    pb::Envelope& start(OutgoingHeader header) {
        envelope.Clear();
        envelope.set_session(header.session);
        envelope.set_seq(header.seq);
        return envelope;
    }
    std::string finish() {
        std::string bytes;
        envelope.SerializeToString(&bytes);
        envelope.Clear();
        return bytes;
    }
    pb::QueryReply* reply(OutgoingHeader header, std::uint32_t query) {
        envelope.Clear();
        return startReply(envelope, header, query);
    }

    // A snapshot of a large mesh is megabytes. Its message is built on an arena whose
    // first block is kept from one snapshot to the next, and serialized into a kept
    // buffer, so the next one reuses memory already paged in instead of mapping (and
    // faulting in) fresh pages for the message, its copy and the bytes each time.
    std::vector<char> snapshotBlock;
    std::string snapshotBytes;
};

FrameEncoder::FrameEncoder() : _impl(std::make_unique<Impl>()) {}
FrameEncoder::~FrameEncoder() = default;

std::string FrameEncoder::welcome(OutgoingHeader header, const WireLimits& limits,
                                  const std::string& viewerName) {
    pb::Welcome* w = _impl->start(header).mutable_welcome();
    w->set_session(header.session);
    w->set_protocol_major(1);
    w->set_protocol_minor(1);
    w->set_viewer_name(viewerName);
    pb::Limits* l = w->mutable_limits();
    l->set_max_frame_bytes(limits.maxFrameBytes);
    l->set_heartbeat_interval_ms(limits.heartbeatIntervalMs);
    l->set_heartbeat_timeout_ms(limits.heartbeatTimeoutMs);
    l->set_max_queued_frames(limits.maxQueuedFrames);
    return _impl->finish();
}

std::string FrameEncoder::refused(OutgoingHeader header, const std::string& reason) {
    pb::Refused* r = _impl->start(header).mutable_refused();
    r->set_reason(reason);
    r->set_protocol_major(1);
    r->set_protocol_minor(1);
    return _impl->finish();
}

std::string FrameEncoder::error(OutgoingHeader header, std::uint64_t offendingSeq,
                                const CommandError& error) {
    pb::Error* e = _impl->start(header).mutable_error();
    e->set_offending_seq(offendingSeq);
    e->set_code(wire::toWire(error.code));
    e->set_field(error.field);
    e->set_message(error.message);
    return _impl->finish();
}

std::string FrameEncoder::heartbeat(OutgoingHeader header) {
    _impl->start(header).mutable_heartbeat();
    return _impl->finish();
}

std::string FrameEncoder::queryError(OutgoingHeader header, std::uint32_t query,
                                     const std::string& error) {
    _impl->reply(header, query)->set_error(error);
    return _impl->finish();
}

std::string FrameEncoder::worldHash(OutgoingHeader header, std::uint32_t query,
                                    const World& world) {
    pb::WorldHash* h = _impl->reply(header, query)->mutable_world_hash();
    h->set_hash(world.hash());
    h->set_entity_count(std::uint32_t(world.entityCount()));
    return _impl->finish();
}

const std::string& FrameEncoder::snapshot(OutgoingHeader header, std::uint32_t query,
                                          const World& world,
                                          const std::vector<EntityKey>& entities) {
    std::size_t used = 0;
    {
        google::protobuf::ArenaOptions options;
        options.initial_block =
            _impl->snapshotBlock.empty() ? nullptr : _impl->snapshotBlock.data();
        options.initial_block_size = _impl->snapshotBlock.size();
        google::protobuf::Arena arena(options);
        auto* envelope = google::protobuf::Arena::CreateMessage<pb::Envelope>(&arena);
        encodeSnapshot(world, entities, startReply(*envelope, header, query)->mutable_snapshot());
        envelope->SerializeToString(&_impl->snapshotBytes);
        used = arena.SpaceAllocated();
    }
    // Kept up to kKeptSnapshotBytes (a selection of several hundred thousand points);
    // beyond, each reply allocates anew and releaseLargeBuffers() gives the memory back.
    if (used > _impl->snapshotBlock.size() && used + used / 4 <= kKeptSnapshotBytes) {
        _impl->snapshotBlock.assign(used + used / 4, 0);
    }
    return _impl->snapshotBytes;
}

void FrameEncoder::releaseLargeBuffers() {
    if (_impl->snapshotBytes.capacity() > kKeptSnapshotBytes) {
        std::string().swap(_impl->snapshotBytes);
    }
}

std::string FrameEncoder::selection(OutgoingHeader header, std::uint32_t query,
                                    const World& world) {
    encodeSelection(world, _impl->reply(header, query)->mutable_selection());
    return _impl->finish();
}

std::string FrameEncoder::camera(OutgoingHeader header, std::uint32_t query,
                                 const CameraState& camera) {
    pb::Camera* c = _impl->reply(header, query)->mutable_camera();
    setVec3(c->mutable_eye(), camera.eye);
    setVec3(c->mutable_target(), camera.target);
    setVec3(c->mutable_up(), camera.up);
    c->set_fov_y_degrees(camera.fovYDegrees);
    c->set_orthographic(camera.orthographic);
    return _impl->finish();
}

std::string FrameEncoder::synced(OutgoingHeader header, std::uint32_t query, std::uint64_t seq) {
    _impl->reply(header, query)->set_synced_seq(seq);
    return _impl->finish();
}

std::string FrameEncoder::screenshot(OutgoingHeader header, std::uint32_t query,
                                     const ScreenshotResult& result) {
    pb::QueryReply* r = _impl->reply(header, query);
    if (!result.error.empty()) {
        r->set_error(result.error);
        return _impl->finish();
    }
    pb::Screenshot* s = r->mutable_screenshot();
    s->set_width(result.width);
    s->set_height(result.height);
    s->set_path(result.path);
    s->set_png(std::string(result.png.begin(), result.png.end()));
    s->set_svg(result.svg);
    return _impl->finish();
}

std::string FrameEncoder::video(OutgoingHeader header, std::uint32_t query,
                                const VideoResult& result) {
    pb::QueryReply* r = _impl->reply(header, query);
    if (!result.error.empty()) {
        r->set_error(result.error);
        return _impl->finish();
    }
    pb::Video* v = r->mutable_video();
    v->set_path(result.path);
    v->set_width(result.width);
    v->set_height(result.height);
    v->set_fps(result.fps);
    v->set_frames(result.frames);
    v->set_from_step(result.fromStep);
    v->set_to_step(result.toStep);
    return _impl->finish();
}

std::string FrameEncoder::event(OutgoingHeader header, const ViewerEvent& event,
                                const World& world) {
    pb::Event* e = _impl->start(header).mutable_event();
    std::visit(
        [&](const auto& ev) {
            using T = std::decay_t<decltype(ev)>;
            if constexpr (std::is_same_v<T, OperatorInvokedEvent>) {
                e->mutable_operator_invoked()->set_op(ev.op.op);
            } else if constexpr (std::is_same_v<T, OperatorFinishRequestEvent>) {
                e->mutable_operator_finish()->set_op(ev.op.op);
            } else if constexpr (std::is_same_v<T, WidgetEventData>) {
                pb::WidgetEvent* w = e->mutable_widget();
                w->set_op(ev.op.op);
                w->set_widget(ev.widget);
                if (!std::holds_alternative<std::monostate>(ev.value)) {
                    encodeWidgetValue(ev.value, w->mutable_value());
                }
            } else if constexpr (std::is_same_v<T, MouseEventData>) {
                pb::MouseEvent* m = e->mutable_mouse();
                m->set_action(pb::MouseAction(int(ev.action)));
                m->set_button(pb::MouseButton(int(ev.button)));
                m->set_modifiers(ev.modifiers);
                m->set_x(ev.x);
                m->set_y(ev.y);
                m->set_wheel_delta(ev.wheelDelta);
                setVec3(m->mutable_ray_origin(), ev.rayOrigin);
                setVec3(m->mutable_ray_direction(), ev.rayDirection);
                if (ev.picked) {
                    m->mutable_picked()->set_kind(wire::toWire(ev.picked->kind));
                    m->mutable_picked()->set_id(ev.picked->id);
                    m->set_picked_owner(ev.picked->owner.value);
                }
                if (ev.pickedVertex)
                    m->set_picked_vertex(ev.pickedVertex->value);
            } else if constexpr (std::is_same_v<T, KeyEventData>) {
                pb::KeyEvent* k = e->mutable_key();
                k->set_action(pb::KeyAction(int(ev.action)));
                k->set_key(ev.key);
                k->set_text(ev.text);
                k->set_modifiers(ev.modifiers);
                k->set_auto_repeat(ev.autoRepeat);
            } else if constexpr (std::is_same_v<T, SelectionChangedEvent>) {
                encodeSelection(world, e->mutable_selection_changed()->mutable_selection());
            } else if constexpr (std::is_same_v<T, VertexEditedEvent>) {
                pb::VertexEdited* v = e->mutable_vertex_edited();
                v->set_mesh(ev.mesh.id);
                v->set_owner(ev.mesh.owner.value);
                v->set_reason(pb::EditReason(int(ev.reason)));
                for (std::uint32_t id : ev.vertexIds)
                    v->add_vertex_ids(id);
                for (double p : ev.positions)
                    v->add_positions(p);
                for (const std::string& offset : ev.exactOffset)
                    v->add_exact_offset(offset);
            } else if constexpr (std::is_same_v<T, AnimationsDoneEvent>) {
                e->mutable_animations_done()->set_barrier(ev.barrier);
            } else if constexpr (std::is_same_v<T, StepPermissionEvent>) {
                pb::StepPermission* p = e->mutable_step_permission();
                p->set_checkpoint(ev.checkpoint);
                p->set_mode(pb::StepMode(int(ev.mode)));
            }
        },
        event);
    return _impl->finish();
}

}  // namespace nb::viewer::net
