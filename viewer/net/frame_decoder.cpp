#include "viewer/net/frame_decoder.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/stubs/logging.h>

#include <limits>
#include <mutex>
#include <numeric>

#include "nubuck/v1/envelope.pb.h"
#include "viewer/net/decode_support.h"
#include "viewer/net/session_decoder.h"
#include "viewer/net/wire_world.h"

namespace nb::viewer::net {

namespace pb = nubuck::v1;
using detail::at;
using detail::badEnum;
using detail::fail;

namespace wire_in {

glm::dvec3 vec3(const pb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}
glm::vec4 color(const pb::Color& c) {
    return {c.r(), c.g(), c.b(), c.a()};
}

CommandResult decodeMeshProperties(const pb::MeshProperties& p, MeshPropertiesUpdate& out) {
    if (p.has_name())
        out.name = p.name();
    if (p.has_render_mode())
        out.renderMode = p.render_mode();
    if (p.has_shading()) {
        if (p.shading() < 0 || p.shading() > pb::SHADING_MODE_UNLIT) {
            return badEnum("properties.shading", p.shading());
        }
        out.shading = ShadingMode(p.shading());
    }
    if (p.has_transparency_mode()) {
        if (p.transparency_mode() < 0 ||
            p.transparency_mode() > pb::TRANSPARENCY_MODE_DEPTH_PEELING) {
            return badEnum("properties.transparency_mode", p.transparency_mode());
        }
        out.transparency = TransparencyMode(p.transparency_mode());
    }
    if (p.has_opacity())
        out.opacity = p.opacity();
    if (p.has_visible())
        out.visible = p.visible();
    if (p.has_world_position())
        out.worldPosition = vec3(p.world_position());
    if (p.has_world_scale())
        out.worldScale = vec3(p.world_scale());
    if (p.has_default_vertex_color())
        out.defaultVertexColor = color(p.default_vertex_color());
    if (p.has_default_edge_color())
        out.defaultEdgeColor = color(p.default_edge_color());
    if (p.has_default_face_color())
        out.defaultFaceColor = color(p.default_face_color());
    if (p.has_default_vertex_size())
        out.defaultVertexSize = p.default_vertex_size();
    if (p.has_default_edge_width())
        out.defaultEdgeWidth = p.default_edge_width();
    if (p.has_element_style()) {
        if (p.element_style() < 0 || p.element_style() > pb::ELEMENT_STYLE_IMPOSTORS) {
            return badEnum("properties.element_style", p.element_style());
        }
        out.elementStyle = ElementStyle(p.element_style());
    }
    if (p.has_hidden_lines())
        out.hiddenLines = p.hidden_lines();
    return std::nullopt;
}

void decodeTextProperties(const pb::TextProperties& p, TextPropertiesUpdate& out) {
    if (p.has_text())
        out.text = p.text();
    if (p.has_world_position())
        out.worldPosition = vec3(p.world_position());
    if (p.has_color())
        out.color = color(p.color());
    if (p.has_size())
        out.size = p.size();
    if (p.has_visible())
        out.visible = p.visible();
}

template <class T>
std::span<const T> view(const google::protobuf::RepeatedField<T>& field) {
    return {field.data(), std::size_t(field.size())};
}

void rationals(const google::protobuf::RepeatedPtrField<pb::Rational>& field,
               std::vector<std::string_view>& out) {
    out.clear();
    out.reserve(std::size_t(field.size()));
    for (const pb::Rational& r : field) {
        out.emplace_back(r.value());
    }
}

// The moved ids: listed, or the dense run first_id, first_id + 1, ... of a block without
// ids (protocol 1.1), one per x, y, z triple.
CommandResult decodeMoveIds(const pb::VertexMoves& mv, VertexMovesView& out) {
    out.denseIds.clear();
    if (mv.ids_size() > 0 || mv.positions_size() == 0) {
        if (mv.first_id() != 0 && mv.ids_size() > 0) {
            return fail(ErrorCode::Malformed, "moved_vertices.first_id",
                        "first_id is for a dense block, which lists no ids");
        }
        out.ids = view(mv.ids());
        return std::nullopt;
    }
    const std::size_t n = std::size_t(mv.positions_size()) / 3;
    if (std::size_t(mv.positions_size()) % 3 != 0) {
        return fail(ErrorCode::CountMismatch, "moved_vertices.positions",
                    std::to_string(mv.positions_size()) +
                        " coordinates of a dense block are not x, y, z triples");
    }
    if (std::uint64_t(mv.first_id()) + n - 1 > 0xFFFFFFFFull) {
        return fail(ErrorCode::OutOfRange, "moved_vertices.first_id",
                    "ids first_id + count overflow 32 bits");
    }
    out.denseIds.resize(n);
    std::iota(out.denseIds.begin(), out.denseIds.end(), mv.first_id());
    out.ids = out.denseIds;
    return std::nullopt;
}

CommandResult decodeGraphDiff(const pb::GraphDiff& d, GraphDiffView& out) {
    out.reset = d.reset();
    out.update = d.update();
    out.moreFollows = d.more_follows();
    const pb::UpdateTotals& totals = d.totals();
    out.totals = {totals.vertices(), totals.edges(), totals.faces(), totals.triangles()};
    out.removedFaces = view(d.removed_faces());
    out.removedEdges = view(d.removed_edges());
    out.removedVertices = view(d.removed_vertices());
    const pb::VertexBlock& av = d.added_vertices();
    out.addedVertices.firstId = av.first_id();
    out.addedVertices.ids = view(av.ids());
    out.addedVertices.positions = view(av.positions());
    rationals(av.exact(), out.addedVertices.exact);
    const pb::EdgeBlock& ae = d.added_edges();
    out.addedEdges.firstId = ae.first_id();
    out.addedEdges.ids = view(ae.ids());
    out.addedEdges.endpoints = view(ae.endpoints());
    const pb::FaceBlock& af = d.added_faces();
    out.addedFaces.firstId = af.first_id();
    out.addedFaces.ids = view(af.ids());
    out.addedFaces.uniformSize = af.uniform_size();
    out.addedFaces.sizes = view(af.sizes());
    out.addedFaces.vertexIds = view(af.vertex_ids());
    out.addedFaces.firstImplicitEdgeId = af.first_implicit_edge_id();
    const pb::VertexMoves& mv = d.moved_vertices();
    if (auto e = decodeMoveIds(mv, out.movedVertices))
        return e;
    out.movedVertices.positions = view(mv.positions());
    rationals(mv.exact(), out.movedVertices.exact);

    out.colors.clear();
    for (int j = 0; j < d.colors_size(); ++j) {
        const pb::ColorAttribute& c = d.colors(j);
        auto kind = wire::elementKindFromWire(c.kind());
        if (!kind)
            return badEnum(at("colors", std::size_t(j)) + ".kind", c.kind());
        out.colors.push_back({*kind, view(c.ids()), view(c.rgba())});
    }
    out.sizes.clear();
    for (int j = 0; j < d.sizes_size(); ++j) {
        const pb::SizeAttribute& s = d.sizes(j);
        auto kind = wire::elementKindFromWire(s.kind());
        if (!kind)
            return badEnum(at("sizes", std::size_t(j)) + ".kind", s.kind());
        out.sizes.push_back({*kind, view(s.ids()), view(s.values())});
    }
    out.flags.clear();
    for (int j = 0; j < d.flags_size(); ++j) {
        const pb::FlagAttribute& f = d.flags(j);
        auto kind = wire::elementKindFromWire(f.kind());
        if (!kind)
            return badEnum(at("flags", std::size_t(j)) + ".kind", f.kind());
        ElementFlag flag;
        if (f.flag() == pb::ELEMENT_FLAG_VISIBLE) {
            flag = ElementFlag::Visible;
        } else if (f.flag() == pb::ELEMENT_FLAG_MASKED) {
            flag = ElementFlag::Masked;
        } else {
            return badEnum(at("flags", std::size_t(j)) + ".flag", f.flag());
        }
        out.flags.push_back({*kind, flag, view(f.set_ids()), view(f.cleared_ids())});
    }
    out.labels.clear();
    for (int j = 0; j < d.labels_size(); ++j) {
        const pb::LabelAttribute& l = d.labels(j);
        auto kind = wire::elementKindFromWire(l.kind());
        if (!kind)
            return badEnum(at("labels", std::size_t(j)) + ".kind", l.kind());
        LabelAttributeView label{*kind, view(l.ids()), {}};
        label.labels.reserve(std::size_t(l.labels_size()));
        for (const std::string& text : l.labels()) {
            label.labels.emplace_back(text);
        }
        out.labels.push_back(std::move(label));
    }
    return std::nullopt;
}

// Clears a graph diff but keeps the capacity of its big repeated fields, so the next
// diff of similar size parses into memory that is already mapped.
void clearKeepingCapacity(pb::GraphDiff& d) {
    d.set_mesh(0);
    d.set_owner(0);
    d.set_reset(false);
    d.set_update(0);
    d.set_more_follows(false);
    d.mutable_removed_faces()->Clear();
    d.mutable_removed_edges()->Clear();
    d.mutable_removed_vertices()->Clear();
    if (d.has_added_vertices())
        d.mutable_added_vertices()->Clear();
    if (d.has_added_edges())
        d.mutable_added_edges()->Clear();
    if (d.has_added_faces())
        d.mutable_added_faces()->Clear();
    if (d.has_moved_vertices())
        d.mutable_moved_vertices()->Clear();
    d.clear_totals();
    d.mutable_colors()->Clear();
    d.mutable_sizes()->Clear();
    d.mutable_flags()->Clear();
    d.mutable_labels()->Clear();
}

CommandResult prefixed(CommandResult result, const char* body) {
    if (result) {
        result->field =
            result->field.empty() ? std::string(body) : std::string(body) + "." + result->field;
    }
    return result;
}

CommandResult dispatchWorldBody(const pb::Envelope& env, ClientInstance sender,
                                WorldCommands& world, GraphDiffView& diff) {
    using detail::resolveOwner;
    switch (env.body_case()) {
        case pb::Envelope::kCreateMesh: {
            MeshPropertiesUpdate props;
            if (auto e = decodeMeshProperties(env.create_mesh().properties(), props)) {
                return prefixed(e, "create_mesh");
            }
            return prefixed(world.createMesh(MeshKey{sender, env.create_mesh().mesh()}, props),
                            "create_mesh");
        }
        case pb::Envelope::kCreateText: {
            TextPropertiesUpdate props;
            decodeTextProperties(env.create_text().properties(), props);
            return prefixed(world.createText(TextKey{sender, env.create_text().text()}, props),
                            "create_text");
        }
        case pb::Envelope::kDestroyEntity: {
            const pb::EntityRef& ref = env.destroy_entity().entity();
            EntityKind kind;
            switch (ref.kind()) {
                case pb::ENTITY_KIND_MESH:
                    kind = EntityKind::Mesh;
                    break;
                case pb::ENTITY_KIND_TEXT:
                    kind = EntityKind::Text;
                    break;
                case pb::ENTITY_KIND_TRANSFORM_GIZMO:
                    kind = EntityKind::TransformGizmo;
                    break;
                default:
                    return prefixed(badEnum("entity.kind", ref.kind()), "destroy_entity");
            }
            return prefixed(world.destroyEntity(EntityKey{kind, sender, ref.id()}),
                            "destroy_entity");
        }
        case pb::Envelope::kSetMeshProperties: {
            MeshPropertiesUpdate props;
            if (auto e = decodeMeshProperties(env.set_mesh_properties().properties(), props)) {
                return prefixed(e, "set_mesh_properties");
            }
            return prefixed(
                world.setMeshProperties(MeshKey{sender, env.set_mesh_properties().mesh()}, props),
                "set_mesh_properties");
        }
        case pb::Envelope::kSetTextProperties: {
            TextPropertiesUpdate props;
            decodeTextProperties(env.set_text_properties().properties(), props);
            return prefixed(
                world.setTextProperties(TextKey{sender, env.set_text_properties().text()}, props),
                "set_text_properties");
        }
        case pb::Envelope::kApplyTransformation:
            return prefixed(
                world.applyTransformation(MeshKey{sender, env.apply_transformation().mesh()}),
                "apply_transformation");
        case pb::Envelope::kGraphDiff: {
            const pb::GraphDiff& d = env.graph_diff();
            if (auto e = decodeGraphDiff(d, diff)) {
                return prefixed(e, "graph_diff");
            }
            return prefixed(
                world.applyGraphDiff(MeshKey{resolveOwner(d.owner(), sender), d.mesh()}, diff),
                "graph_diff");
        }
        default:
            return fail(ErrorCode::NotAllowed, "body", "not a world message");
    }
}

}  // namespace wire_in

using namespace wire_in;

class FrameDecoder::Impl {
public:
    pb::Envelope envelope;
    GraphDiffView diff;  // reused: its vectors keep their capacity
};

FrameDecoder::FrameDecoder() : _impl(std::make_unique<Impl>()) {
    // Protobuf logs every string that is not UTF-8 to stderr; a hostile client could flood
    // it. The frame is rejected with an Error (and logged by the core) instead.
    static std::once_flag quiet;
    std::call_once(quiet, [] { google::protobuf::SetLogHandler(nullptr); });
}
FrameDecoder::~FrameDecoder() = default;

CommandResult FrameDecoder::parse(std::span<const std::uint8_t> frame, FrameHeader* header) {
    pb::Envelope& env = _impl->envelope;
    if (env.body_case() == pb::Envelope::kGraphDiff) {
        clearKeepingCapacity(*env.mutable_graph_diff());
        env.set_session(0);
        env.set_seq(0);
    } else {
        env.Clear();
    }
    if (frame.size() > std::size_t(std::numeric_limits<int>::max())) {
        return fail(ErrorCode::FrameTooLarge, "", "frame too large to parse");
    }
    google::protobuf::io::CodedInputStream input(frame.data(), int(frame.size()));
    if (!env.MergeFromCodedStream(&input) || !input.ConsumedEntireMessage()) {
        env.Clear();
        return fail(ErrorCode::Malformed, "",
                    "the frame is not a nubuck.v1.Envelope (or a string in it is not UTF-8)");
    }
    header->session = env.session();
    header->seq = env.seq();
    switch (env.body_case()) {
        case pb::Envelope::BODY_NOT_SET:
            header->body = BodyKind::None;
            header->bodyName = "";
            break;
        case pb::Envelope::kHello:
            header->body = BodyKind::Hello;
            break;
        case pb::Envelope::kHeartbeat:
            header->body = BodyKind::Heartbeat;
            break;
        case pb::Envelope::kGoodbye:
            header->body = BodyKind::Goodbye;
            break;
        case pb::Envelope::kCreateMesh:
        case pb::Envelope::kCreateText:
        case pb::Envelope::kDestroyEntity:
        case pb::Envelope::kSetMeshProperties:
        case pb::Envelope::kSetTextProperties:
        case pb::Envelope::kApplyTransformation:
        case pb::Envelope::kGraphDiff:
            header->body = BodyKind::World;
            break;
        case pb::Envelope::kWelcome:
        case pb::Envelope::kRefused:
        case pb::Envelope::kError:
        case pb::Envelope::kQueryReply:
        case pb::Envelope::kEvent:
            header->body = BodyKind::ViewerOnly;
            break;
        default:
            header->body = BodyKind::Session;
            break;
    }
    if (header->body != BodyKind::None) {
        const auto* field = pb::Envelope::descriptor()->FindFieldByNumber(int(env.body_case()));
        header->bodyName = field ? field->name().c_str() : "body";
    }
    return std::nullopt;
}

HelloMessage FrameDecoder::hello() const {
    const pb::Hello& h = _impl->envelope.hello();
    HelloMessage m;
    m.protocolMajor = h.protocol_major();
    m.protocolMinor = h.protocol_minor();
    m.clientName = h.client_name();
    m.accessToken = h.access_token();
    m.instance = ClientInstance{h.client_instance()};
    switch (h.role()) {
        case pb::PEER_ROLE_OPERATOR_HOST:
            m.role = PeerRole::OperatorHost;
            break;
        case pb::PEER_ROLE_STUDENT_VIEWER:
            m.role = PeerRole::StudentViewer;
            break;
        default:
            m.role = PeerRole::Client;
            break;
    }
    m.resync = h.resync();
    return m;
}

CommandResult FrameDecoder::dispatch(ClientInstance sender, WorldCommands& world,
                                     SessionMessages& session) {
    const pb::Envelope& env = _impl->envelope;
    switch (env.body_case()) {
        case pb::Envelope::kHeartbeat:
            return session.onHeartbeat();
        case pb::Envelope::kGoodbye:
            return session.onGoodbye(env.goodbye().reason());
        case pb::Envelope::kCreateMesh:
        case pb::Envelope::kCreateText:
        case pb::Envelope::kDestroyEntity:
        case pb::Envelope::kSetMeshProperties:
        case pb::Envelope::kSetTextProperties:
        case pb::Envelope::kApplyTransformation:
        case pb::Envelope::kGraphDiff:
            return dispatchWorldBody(env, sender, world, _impl->diff);
        case pb::Envelope::BODY_NOT_SET:
            if (!env.GetReflection()->GetUnknownFields(env).empty()) {
                // A body this viewer's schema does not know: a newer protocol minor.
                return fail(ErrorCode::Unsupported, "body",
                            "the envelope carries a message this viewer does not know");
            }
            return fail(ErrorCode::Malformed, "body", "the envelope carries no message");
        case pb::Envelope::kHello:
            return fail(ErrorCode::NotAllowed, "hello", "the handshake is already done");
        case pb::Envelope::kWelcome:
        case pb::Envelope::kRefused:
        case pb::Envelope::kError:
        case pb::Envelope::kQueryReply:
        case pb::Envelope::kEvent:
            return fail(ErrorCode::NotAllowed, "body", "only the viewer sends this message");
        default:
            return decodeSessionBody(env, sender, session);
    }
}

}  // namespace nb::viewer::net
