#include "viewer/net/lecture_codec.h"

#include <algorithm>
#include <limits>

#include "nubuck/v1/lecture.pb.h"
#include "viewer/net/decode_support.h"
#include "viewer/net/wire_enums.h"
#include "viewer/net/wire_world.h"

namespace nb::viewer::net {

namespace pb = nubuck::v1;
using detail::fail;

namespace {

void encodeCamera(const CameraState& c, pb::Camera* out) {
    wire_out::setVec3(out->mutable_eye(), c.eye);
    wire_out::setVec3(out->mutable_target(), c.target);
    wire_out::setVec3(out->mutable_up(), c.up);
    out->set_fov_y_degrees(c.fovYDegrees);
    out->set_orthographic(c.orthographic);
}

glm::dvec3 vec3(const pb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

std::optional<CameraState> decodeCamera(const pb::Camera& c) {
    CameraState s;
    s.eye = vec3(c.eye());
    s.target = vec3(c.target());
    s.up = vec3(c.up());
    s.fovYDegrees = c.fov_y_degrees();
    s.orthographic = c.orthographic();
    const double values[] = {s.eye.x,    s.eye.y, s.eye.z, s.target.x, s.target.y,
                             s.target.z, s.up.x,  s.up.y,  s.up.z,     s.fovYDegrees};
    for (double v : values) {
        if (!std::isfinite(v))
            return std::nullopt;
    }
    if (s.fovYDegrees <= 0.0 || s.fovYDegrees >= 180.0)
        return std::nullopt;
    return s;
}

void setOptionalVec3(pb::Vec3* out, const glm::dvec3& v) {
    wire_out::setVec3(out, v);
}

void encodeMeshUpdate(const MeshPropertiesUpdate& u, pb::MeshProperties* out) {
    if (u.name)
        out->set_name(*u.name);
    if (u.renderMode)
        out->set_render_mode(*u.renderMode);
    if (u.shading)
        out->set_shading(pb::ShadingMode(int(*u.shading)));
    if (u.transparency)
        out->set_transparency_mode(pb::TransparencyMode(int(*u.transparency)));
    if (u.opacity)
        out->set_opacity(*u.opacity);
    if (u.visible)
        out->set_visible(*u.visible);
    if (u.worldPosition)
        setOptionalVec3(out->mutable_world_position(), *u.worldPosition);
    if (u.worldScale)
        setOptionalVec3(out->mutable_world_scale(), *u.worldScale);
    if (u.defaultVertexColor)
        wire_out::setColor(out->mutable_default_vertex_color(), *u.defaultVertexColor);
    if (u.defaultEdgeColor)
        wire_out::setColor(out->mutable_default_edge_color(), *u.defaultEdgeColor);
    if (u.defaultFaceColor)
        wire_out::setColor(out->mutable_default_face_color(), *u.defaultFaceColor);
    if (u.defaultVertexSize)
        out->set_default_vertex_size(*u.defaultVertexSize);
    if (u.defaultEdgeWidth)
        out->set_default_edge_width(*u.defaultEdgeWidth);
    if (u.elementStyle)
        out->set_element_style(pb::ElementStyle(int(*u.elementStyle)));
    if (u.hiddenLines)
        out->set_hidden_lines(*u.hiddenLines);
}

void encodeTextUpdate(const TextPropertiesUpdate& u, pb::TextProperties* out) {
    if (u.text)
        out->set_text(*u.text);
    if (u.worldPosition)
        setOptionalVec3(out->mutable_world_position(), *u.worldPosition);
    if (u.color)
        wire_out::setColor(out->mutable_color(), *u.color);
    if (u.size)
        out->set_size(*u.size);
    if (u.visible)
        out->set_visible(*u.visible);
}

template <typename T, typename Field>
void append(Field* field, std::span<const T> values) {
    field->Add(values.begin(), values.end());
}

void appendRationals(google::protobuf::RepeatedPtrField<pb::Rational>* out,
                     const std::vector<std::string_view>& texts) {
    for (std::string_view t : texts)
        out->Add()->set_value(std::string(t));
}

// The diff as the world applied it (the inverse of wire_in::decodeGraphDiff).
void encodeDiff(const GraphDiffView& d, pb::GraphDiff* out) {
    out->set_reset(d.reset);
    out->set_update(d.update);
    out->set_more_follows(d.moreFollows);
    const UpdateTotalsView& hint = d.totals;
    if (hint.vertices != 0 || hint.edges != 0 || hint.faces != 0 || hint.triangles != 0) {
        pb::UpdateTotals* totals = out->mutable_totals();
        totals->set_vertices(hint.vertices);
        totals->set_edges(hint.edges);
        totals->set_faces(hint.faces);
        totals->set_triangles(hint.triangles);
    }
    append(out->mutable_removed_faces(), d.removedFaces);
    append(out->mutable_removed_edges(), d.removedEdges);
    append(out->mutable_removed_vertices(), d.removedVertices);
    if (d.addedVertices.count() > 0 || d.addedVertices.firstId != 0) {
        pb::VertexBlock* v = out->mutable_added_vertices();
        v->set_first_id(d.addedVertices.firstId);
        append(v->mutable_ids(), d.addedVertices.ids);
        append(v->mutable_positions(), d.addedVertices.positions);
        appendRationals(v->mutable_exact(), d.addedVertices.exact);
    }
    if (d.addedEdges.count() > 0 || d.addedEdges.firstId != 0) {
        pb::EdgeBlock* e = out->mutable_added_edges();
        e->set_first_id(d.addedEdges.firstId);
        append(e->mutable_ids(), d.addedEdges.ids);
        append(e->mutable_endpoints(), d.addedEdges.endpoints);
    }
    if (!d.addedFaces.vertexIds.empty() || d.addedFaces.firstId != 0 ||
        d.addedFaces.firstImplicitEdgeId != 0) {
        pb::FaceBlock* f = out->mutable_added_faces();
        f->set_first_id(d.addedFaces.firstId);
        append(f->mutable_ids(), d.addedFaces.ids);
        f->set_uniform_size(d.addedFaces.uniformSize);
        append(f->mutable_sizes(), d.addedFaces.sizes);
        append(f->mutable_vertex_ids(), d.addedFaces.vertexIds);
        f->set_first_implicit_edge_id(d.addedFaces.firstImplicitEdgeId);
    }
    if (!d.movedVertices.ids.empty()) {
        pb::VertexMoves* m = out->mutable_moved_vertices();
        append(m->mutable_ids(), d.movedVertices.ids);
        append(m->mutable_positions(), d.movedVertices.positions);
        appendRationals(m->mutable_exact(), d.movedVertices.exact);
    }
    for (const ColorAttributeView& c : d.colors) {
        pb::ColorAttribute* a = out->add_colors();
        a->set_kind(wire::toWire(c.kind));
        append(a->mutable_ids(), c.ids);
        append(a->mutable_rgba(), c.rgba);
    }
    for (const SizeAttributeView& s : d.sizes) {
        pb::SizeAttribute* a = out->add_sizes();
        a->set_kind(wire::toWire(s.kind));
        append(a->mutable_ids(), s.ids);
        append(a->mutable_values(), s.values);
    }
    for (const FlagAttributeView& f : d.flags) {
        pb::FlagAttribute* a = out->add_flags();
        a->set_kind(wire::toWire(f.kind));
        a->set_flag(f.flag == ElementFlag::Visible ? pb::ELEMENT_FLAG_VISIBLE
                                                   : pb::ELEMENT_FLAG_MASKED);
        append(a->mutable_set_ids(), f.setIds);
        append(a->mutable_cleared_ids(), f.clearedIds);
    }
    for (const LabelAttributeView& l : d.labels) {
        pb::LabelAttribute* a = out->add_labels();
        a->set_kind(wire::toWire(l.kind));
        append(a->mutable_ids(), l.ids);
        for (std::string_view t : l.labels)
            a->add_labels(std::string(t));
    }
}

void encodeClient(ClientInstance instance, const std::string& name, bool connected,
                  pb::LectureClient* out) {
    out->set_instance(instance.value);
    out->set_name(name);
    out->set_connected(connected);
}

}  // namespace

// --- LectureEncoder ------------------------------------------------------------------------

class LectureEncoder::Impl {
public:
    pb::LectureUpdate update;
};

LectureEncoder::LectureEncoder(std::uint64_t lecture, const World& world)
    : _lecture(lecture), _world(world), _impl(std::make_unique<Impl>()) {}
LectureEncoder::~LectureEncoder() = default;

namespace {

// Starts a numbered update in `u` (cleared first).
pb::LectureUpdate& start(pb::LectureUpdate& u, std::uint64_t lecture, std::uint64_t sequence,
                         ClientInstance owner) {
    u.Clear();
    (void)lecture;  // in heartbeats and snapshots only: a one-vertex move stays small
    u.set_sequence(sequence);
    u.set_owner(owner.value);
    return u;
}

}  // namespace

#define NB_LECTURE_UPDATE(owner) start(_impl->update, _lecture, ++_sequence, (owner))

CommandResult LectureEncoder::createMesh(MeshKey mesh, const MeshPropertiesUpdate& properties) {
    pb::CreateMesh* m = NB_LECTURE_UPDATE(mesh.owner).mutable_world()->mutable_create_mesh();
    m->set_mesh(mesh.id);
    encodeMeshUpdate(properties, m->mutable_properties());
    _updates.push_back(_impl->update.SerializeAsString());
    return std::nullopt;
}

CommandResult LectureEncoder::createText(TextKey text, const TextPropertiesUpdate& properties) {
    pb::CreateText* t = NB_LECTURE_UPDATE(text.owner).mutable_world()->mutable_create_text();
    t->set_text(text.id);
    encodeTextUpdate(properties, t->mutable_properties());
    _updates.push_back(_impl->update.SerializeAsString());
    return std::nullopt;
}

CommandResult LectureEncoder::destroyEntity(EntityKey entity) {
    std::erase_if(_edited, [&](const auto& e) {
        return entity.kind == EntityKind::Mesh && e.first == MeshKey{entity.owner, entity.id};
    });
    pb::EntityRef* ref =
        NB_LECTURE_UPDATE(entity.owner).mutable_world()->mutable_destroy_entity()->mutable_entity();
    ref->set_kind(wire::toWire(entity.kind));
    ref->set_id(entity.id);
    _updates.push_back(_impl->update.SerializeAsString());
    return std::nullopt;
}

CommandResult LectureEncoder::setMeshProperties(MeshKey mesh,
                                                const MeshPropertiesUpdate& properties) {
    pb::SetMeshProperties* m =
        NB_LECTURE_UPDATE(mesh.owner).mutable_world()->mutable_set_mesh_properties();
    m->set_mesh(mesh.id);
    encodeMeshUpdate(properties, m->mutable_properties());
    _updates.push_back(_impl->update.SerializeAsString());
    return std::nullopt;
}

CommandResult LectureEncoder::setTextProperties(TextKey text,
                                                const TextPropertiesUpdate& properties) {
    pb::SetTextProperties* t =
        NB_LECTURE_UPDATE(text.owner).mutable_world()->mutable_set_text_properties();
    t->set_text(text.id);
    encodeTextUpdate(properties, t->mutable_properties());
    _updates.push_back(_impl->update.SerializeAsString());
    return std::nullopt;
}

CommandResult LectureEncoder::applyTransformation(MeshKey mesh) {
    NB_LECTURE_UPDATE(mesh.owner)
        .mutable_world()
        ->mutable_apply_transformation()
        ->set_mesh(mesh.id);
    _updates.push_back(_impl->update.SerializeAsString());
    return std::nullopt;
}

CommandResult LectureEncoder::applyGraphDiff(MeshKey mesh, const GraphDiffView& diff) {
    // The owner travels once, in the update (graph_diff.owner 0 = the update's owner).
    pb::GraphDiff* d = NB_LECTURE_UPDATE(mesh.owner).mutable_world()->mutable_graph_diff();
    d->set_mesh(mesh.id);
    encodeDiff(diff, d);
    _updates.push_back(_impl->update.SerializeAsString());
    return std::nullopt;
}

void LectureEncoder::clientChanged(ClientInstance client, const std::string& name, bool connected) {
    encodeClient(client, name, connected, NB_LECTURE_UPDATE(client).mutable_client());
    _updates.push_back(_impl->update.SerializeAsString());
}

void LectureEncoder::clientEntitiesRemoved(ClientInstance client) {
    std::erase_if(_edited, [&](const auto& e) { return e.first.owner == client; });
    NB_LECTURE_UPDATE(client).set_remove_client_entities(true);
    _updates.push_back(_impl->update.SerializeAsString());
}

void LectureEncoder::worldCleared() {
    // A presenter's world is never cleared; a relay's copy has no encoder.
    _edited.clear();
}

void LectureEncoder::camera(const CameraState& camera) {
    flushEdits();
    encodeCamera(camera, NB_LECTURE_UPDATE(ClientInstance{}).mutable_camera());
    _updates.push_back(_impl->update.SerializeAsString());
}

void LectureEncoder::pointer(const LecturePointer& pointer) {
    flushEdits();
    pb::LecturePointer* p = NB_LECTURE_UPDATE(ClientInstance{}).mutable_pointer();
    p->set_inside(pointer.inside);
    p->set_x(pointer.x);
    p->set_y(pointer.y);
    _updates.push_back(_impl->update.SerializeAsString());
}

#undef NB_LECTURE_UPDATE

void LectureEncoder::graphEdited(MeshKey mesh, std::uint64_t revision) {
    for (const auto& e : _edited) {
        if (e.first == mesh)
            return;  // the first edit's revision covers the later ones
    }
    _edited.emplace_back(mesh, revision - 1);
}

void LectureEncoder::flushEdits() {
    if (_edited.empty())
        return;
    std::vector<std::pair<MeshKey, std::uint64_t>> edited;
    edited.swap(_edited);
    std::vector<std::uint32_t> moveIds, colorIds[3], sizeIds[3];
    std::vector<double> positions;
    std::vector<std::uint32_t> colors[3];
    std::vector<float> sizes[3];
    for (const auto& [key, since] : edited) {
        const Mesh* mesh = _world.mesh(key);
        if (!mesh || mesh->createdRevision() > since)
            continue;
        const MeshChanges changes = mesh->changesSince(since);
        const MeshGraph& g = mesh->graph();
        moveIds.clear();
        positions.clear();
        for (auto& v : colorIds)
            v.clear();
        for (auto& v : sizeIds)
            v.clear();
        for (auto& v : colors)
            v.clear();
        for (auto& v : sizes)
            v.clear();
        // Only live elements: direct edits never add or remove any.
        auto scan = [&](int k, const std::vector<SlotRange>& ranges, std::uint8_t bits,
                        std::span<const std::uint32_t> ids, std::span<const std::uint8_t> states,
                        std::span<const std::uint32_t> cs, std::span<const float> ss) {
            for (const SlotRange& r : ranges) {
                for (Slot s = r.begin; s < r.end && s < ids.size(); ++s) {
                    if (!(states[s] & kStateAlive))
                        continue;
                    if (k == 0 && (bits & kChangedPosition)) {
                        moveIds.push_back(ids[s]);
                        positions.insert(positions.end(), g.positions().begin() + 3 * s,
                                         g.positions().begin() + 3 * s + 3);
                    }
                    if ((bits & kChangedColor) && (states[s] & kStateOwnColor) && s < cs.size()) {
                        colorIds[k].push_back(ids[s]);
                        colors[k].push_back(cs[s]);
                    }
                    if ((bits & kChangedSize) && (states[s] & kStateOwnSize) && s < ss.size()) {
                        sizeIds[k].push_back(ids[s]);
                        sizes[k].push_back(ss[s]);
                    }
                }
            }
        };
        // A journal that overflowed says "everything": every live slot is read then.
        auto all = [](std::uint32_t count) { return std::vector<SlotRange>{{0, count}}; };
        const std::uint8_t allBits = kChangedPosition | kChangedColor | kChangedSize;
        scan(0, changes.full ? all(g.vertexSlotCount()) : changes.vertices,
             changes.full ? allBits : changes.vertexBits, g.vertexIds(), g.vertexStates(),
             g.vertexColors(), g.vertexSizes());
        scan(1, changes.full ? all(g.edgeSlotCount()) : changes.edges,
             changes.full ? allBits : changes.edgeBits, g.edgeIds(), g.edgeStates(), g.edgeColors(),
             g.edgeSizes());
        // Face colours are journaled by their triangles: each names its face slot.
        std::vector<SlotRange> faceSlots;
        if (changes.full) {
            faceSlots = all(g.faceSlotCount());
        } else if (changes.triangleBits & kChangedColor) {
            const auto triangleFaces = g.triangleFaces();
            std::vector<Slot> faces;
            for (const SlotRange& r : changes.triangles) {
                for (std::uint32_t t = r.begin; t < r.end && t < triangleFaces.size(); ++t) {
                    if (triangleFaces[t] != kNoSlot)
                        faces.push_back(triangleFaces[t]);
                }
            }
            std::sort(faces.begin(), faces.end());
            faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
            for (Slot f : faces)
                faceSlots.push_back({f, f + 1});
        }
        scan(2, faceSlots, changes.full ? allBits : std::uint8_t(kChangedColor), g.faceIds(),
             g.faceStates(), g.faceColors(), {});
        GraphDiffView diff;
        diff.movedVertices.ids = moveIds;
        diff.movedVertices.positions = positions;
        for (int k = 0; k < 3; ++k) {
            const ElementKind kind = k == 0   ? ElementKind::Vertex
                                     : k == 1 ? ElementKind::Edge
                                              : ElementKind::Face;
            if (!colorIds[k].empty())
                diff.colors.push_back({kind, colorIds[k], colors[k]});
            if (!sizeIds[k].empty())
                diff.sizes.push_back({kind, sizeIds[k], sizes[k]});
        }
        if (!diff.movedVertices.ids.empty() || !diff.colors.empty() || !diff.sizes.empty())
            applyGraphDiff(key, diff);
    }
}

std::vector<std::string> LectureEncoder::takeUpdates() {
    flushEdits();
    std::vector<std::string> out;
    out.swap(_updates);
    return out;
}

std::string LectureEncoder::heartbeat() const {
    pb::LectureUpdate u;
    u.set_lecture(_lecture);
    u.set_sequence(_sequence);
    u.mutable_heartbeat();
    return u.SerializeAsString();
}

std::string LectureEncoder::snapshot(const std::optional<CameraState>& camera,
                                     const std::string& presenter) const {
    return encodeLectureSnapshot(_world, _lecture, _sequence, 0, camera, presenter);
}

std::string encodeLectureSnapshot(const World& world, std::uint64_t lecture, std::uint64_t sequence,
                                  std::uint64_t request, const std::optional<CameraState>& camera,
                                  const std::string& presenter,
                                  const std::optional<LecturePointer>& pointer) {
    pb::LectureSnapshot s;
    s.set_lecture(lecture);
    s.set_sequence(sequence);
    s.set_request(request);
    s.set_presenter(presenter);
    for (const auto& [instance, record] : world.clients())
        encodeClient(instance, record.name, record.connected, s.add_clients());
    wire_out::encodeSnapshot(world, {}, s.mutable_world());
    if (camera)
        encodeCamera(*camera, s.mutable_camera());
    if (pointer) {
        s.mutable_pointer()->set_inside(pointer->inside);
        s.mutable_pointer()->set_x(pointer->x);
        s.mutable_pointer()->set_y(pointer->y);
    }
    return s.SerializeAsString();
}

// --- LectureDecoder ------------------------------------------------------------------------

class LectureDecoder::Impl {
public:
    pb::LectureUpdate update;
    pb::LectureSnapshot snapshot;
    GraphDiffView diff;
};

LectureDecoder::LectureDecoder() : _impl(std::make_unique<Impl>()) {}
LectureDecoder::~LectureDecoder() = default;

std::string LectureDecoder::snapshotRequest(std::uint64_t request) {
    pb::LectureSnapshotRequest r;
    r.set_protocol_major(1);
    r.set_request(request);
    return r.SerializeAsString();
}

std::optional<std::uint64_t> LectureDecoder::parseSnapshotRequest(
    std::span<const std::uint8_t> frame) {
    pb::LectureSnapshotRequest r;
    if (frame.size() > 1024 || !r.ParseFromArray(frame.data(), int(frame.size())) ||
        r.protocol_major() != 1) {
        return std::nullopt;
    }
    return r.request();
}

std::string LectureDecoder::refusedSnapshot(std::uint64_t request, const std::string& reason) {
    pb::LectureSnapshot s;
    s.set_request(request);
    s.set_refused(reason);
    return s.SerializeAsString();
}

CommandResult LectureDecoder::parseUpdate(std::span<const std::uint8_t> frame,
                                          LectureUpdateHeader* header) {
    pb::LectureUpdate& u = _impl->update;
    u.Clear();
    if (frame.size() > std::size_t(std::numeric_limits<int>::max()) ||
        !u.ParseFromArray(frame.data(), int(frame.size()))) {
        return fail(ErrorCode::Malformed, "", "not a lecture update");
    }
    if (u.has_heartbeat() ? u.lecture() == 0 : u.sequence() == 0) {
        return fail(ErrorCode::Malformed, "sequence",
                    "a heartbeat needs its lecture, an update its number");
    }
    if (u.change_case() == pb::LectureUpdate::CHANGE_NOT_SET) {
        return fail(ErrorCode::Malformed, "change", "the update carries no change");
    }
    header->lecture = u.lecture();
    header->sequence = u.sequence();
    header->heartbeat = u.has_heartbeat();
    return std::nullopt;
}

CommandResult LectureDecoder::applyUpdate(World& world, LectureSideEffects* effects) {
    const pb::LectureUpdate& u = _impl->update;
    const ClientInstance owner{u.owner()};
    switch (u.change_case()) {
        case pb::LectureUpdate::kWorld:
            if (owner.value == 0)
                return fail(ErrorCode::Malformed, "owner", "a world change needs its owner");
            return wire_in::dispatchWorldBody(u.world(), owner, world, _impl->diff);
        case pb::LectureUpdate::kClient: {
            const pb::LectureClient& c = u.client();
            if (c.instance() == 0)
                return fail(ErrorCode::Malformed, "client.instance", "a client needs its instance");
            world.clientConnected(ClientInstance{c.instance()}, c.name());
            if (!c.connected())
                world.clientDisconnected(ClientInstance{c.instance()});
            return std::nullopt;
        }
        case pb::LectureUpdate::kRemoveClientEntities:
            world.removeClientEntities(owner);
            return std::nullopt;
        case pb::LectureUpdate::kCamera: {
            auto camera = decodeCamera(u.camera());
            if (!camera)
                return fail(ErrorCode::OutOfRange, "camera", "not a valid camera");
            effects->camera = camera;
            return std::nullopt;
        }
        case pb::LectureUpdate::kPointer: {
            const pb::LecturePointer& p = u.pointer();
            if (!(p.x() >= 0.0 && p.x() <= 1.0 && p.y() >= 0.0 && p.y() <= 1.0))
                return fail(ErrorCode::OutOfRange, "pointer", "not a position in [0, 1]");
            effects->pointer = LecturePointer{p.inside(), p.x(), p.y()};
            return std::nullopt;
        }
        case pb::LectureUpdate::kHeartbeat:
            return std::nullopt;
        default:
            return fail(ErrorCode::Malformed, "change", "the update carries no change");
    }
}

CommandResult LectureDecoder::dispatchWorldChange(WorldCommands& target) {
    const pb::LectureUpdate& u = _impl->update;
    if (u.change_case() != pb::LectureUpdate::kWorld)
        return std::nullopt;
    return wire_in::dispatchWorldBody(u.world(), ClientInstance{u.owner()}, target, _impl->diff);
}

CommandResult LectureDecoder::applySnapshot(std::span<const std::uint8_t> frame, World& world,
                                            LectureSnapshotInfo* info) {
    pb::LectureSnapshot& s = _impl->snapshot;
    s.Clear();
    if (frame.size() > std::size_t(std::numeric_limits<int>::max()) ||
        !s.ParseFromArray(frame.data(), int(frame.size()))) {
        return fail(ErrorCode::Malformed, "", "not a lecture snapshot");
    }
    info->request = s.request();
    if (!s.refused().empty()) {
        return fail(ErrorCode::NotAllowed, "refused", s.refused());
    }
    if (s.lecture() == 0) {
        return fail(ErrorCode::Malformed, "lecture", "a snapshot needs its lecture");
    }
    // Applied in one go on the world's thread, so nothing is drawn in between; a
    // snapshot that fails half way leaves an empty world (never a half-applied one).
    auto failed = [&world](CommandError e) -> CommandResult {
        world.clear();
        return e;
    };
    world.clear();
    for (const pb::LectureClient& c : s.clients()) {
        if (c.instance() == 0)
            return failed(
                fail(ErrorCode::Malformed, "clients.instance", "a client needs its instance"));
        world.clientConnected(ClientInstance{c.instance()}, c.name());
        if (!c.connected())
            world.clientDisconnected(ClientInstance{c.instance()});
    }
    pb::Envelope body;
    for (const pb::MeshSnapshot& m : s.world().meshes()) {
        const ClientInstance owner{m.owner()};
        if (owner.value == 0)
            return failed(
                fail(ErrorCode::Malformed, "world.meshes.owner", "a mesh needs its owner"));
        body.Clear();
        pb::CreateMesh* create = body.mutable_create_mesh();
        create->set_mesh(m.mesh());
        *create->mutable_properties() = m.properties();
        if (auto e = wire_in::dispatchWorldBody(body, owner, world, _impl->diff))
            return failed(*e);
        if (auto e = wire_in::decodeGraphDiff(m.graph(), _impl->diff))
            return failed(*e);
        if (auto e = world.applyGraphDiff(MeshKey{owner, m.mesh()}, _impl->diff))
            return failed(*e);
    }
    for (const pb::TextSnapshot& t : s.world().texts()) {
        const ClientInstance owner{t.owner()};
        if (owner.value == 0)
            return failed(
                fail(ErrorCode::Malformed, "world.texts.owner", "a text needs its owner"));
        body.Clear();
        pb::CreateText* create = body.mutable_create_text();
        create->set_text(t.text());
        *create->mutable_properties() = t.properties();
        if (auto e = wire_in::dispatchWorldBody(body, owner, world, _impl->diff))
            return failed(*e);
    }
    if (world.hash() != s.world().world_hash()) {
        return failed(fail(ErrorCode::CountMismatch, "world.world_hash",
                           "the snapshot's content does not give its world hash"));
    }
    info->lecture = s.lecture();
    info->sequence = s.sequence();
    info->presenter = s.presenter();
    info->camera = s.has_camera() ? decodeCamera(s.camera()) : std::nullopt;
    info->pointer = s.has_pointer() ? std::optional<LecturePointer>(LecturePointer{
                                          s.pointer().inside(), s.pointer().x(), s.pointer().y()})
                                    : std::nullopt;
    return std::nullopt;
}

}  // namespace nb::viewer::net
