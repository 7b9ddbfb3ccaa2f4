#include "frame_builder.h"

#include "nubuck/v1/envelope.pb.h"

namespace nb::harness {

namespace {

namespace pb = nubuck::v1;

pb::Envelope envelope(std::uint32_t session, std::uint64_t seq) {
    pb::Envelope e;
    e.set_session(session);
    e.set_seq(seq);
    return e;
}

std::string serialize(const pb::Envelope& e) {
    std::string out;
    e.SerializeToString(&out);
    return out;
}

template <class Field, class Values>
void fill(Field* field, const Values& values) {
    for (const auto& v : values)
        field->Add(v);
}

}  // namespace

std::string helloFrame(std::uint64_t seq, std::uint64_t clientInstance, const std::string& name,
                       std::uint32_t protocolMajor, bool resync) {
    pb::Envelope e = envelope(0, seq);
    pb::Hello* h = e.mutable_hello();
    h->set_protocol_major(protocolMajor);
    h->set_protocol_minor(0);
    h->set_client_name(name);
    h->set_client_instance(clientInstance);
    h->set_role(pb::PEER_ROLE_CLIENT);
    h->set_resync(resync);
    return serialize(e);
}

std::string heartbeatFrame(std::uint32_t session, std::uint64_t seq) {
    pb::Envelope e = envelope(session, seq);
    e.mutable_heartbeat();
    return serialize(e);
}

std::string goodbyeFrame(std::uint32_t session, std::uint64_t seq) {
    pb::Envelope e = envelope(session, seq);
    e.mutable_goodbye()->set_reason("done");
    return serialize(e);
}

std::string createMeshFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t mesh,
                            const std::string& name) {
    pb::Envelope e = envelope(session, seq);
    pb::CreateMesh* c = e.mutable_create_mesh();
    c->set_mesh(mesh);
    c->mutable_properties()->set_name(name);
    return serialize(e);
}

std::string createTextFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t text,
                            const std::string& content, double size) {
    pb::Envelope e = envelope(session, seq);
    pb::CreateText* c = e.mutable_create_text();
    c->set_text(text);
    c->mutable_properties()->set_text(content);
    c->mutable_properties()->set_size(float(size));
    return serialize(e);
}

std::string setMeshPropertiesFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t mesh,
                                   std::optional<float> opacity, std::optional<double> uniformScale,
                                   std::optional<std::uint32_t> renderMode) {
    pb::Envelope e = envelope(session, seq);
    pb::SetMeshProperties* s = e.mutable_set_mesh_properties();
    s->set_mesh(mesh);
    if (opacity)
        s->mutable_properties()->set_opacity(*opacity);
    if (uniformScale) {
        pb::Vec3* v = s->mutable_properties()->mutable_world_scale();
        v->set_x(*uniformScale);
        v->set_y(*uniformScale);
        v->set_z(*uniformScale);
    }
    if (renderMode)
        s->mutable_properties()->set_render_mode(*renderMode);
    return serialize(e);
}

std::string destroyMeshFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t mesh) {
    pb::Envelope e = envelope(session, seq);
    pb::EntityRef* r = e.mutable_destroy_entity()->mutable_entity();
    r->set_kind(pb::ENTITY_KIND_MESH);
    r->set_id(mesh);
    return serialize(e);
}

std::string applyTransformationFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t mesh) {
    pb::Envelope e = envelope(session, seq);
    e.mutable_apply_transformation()->set_mesh(mesh);
    return serialize(e);
}

std::string graphDiffFrame(std::uint32_t session, std::uint64_t seq, const GraphDiffSpec& d) {
    pb::Envelope e = envelope(session, seq);
    pb::GraphDiff* g = e.mutable_graph_diff();
    g->set_mesh(d.mesh);
    g->set_owner(d.owner);
    g->set_reset(d.reset);
    g->set_update(d.update);
    g->set_more_follows(d.moreFollows);
    fill(g->mutable_removed_faces(), d.removedFaces);
    fill(g->mutable_removed_edges(), d.removedEdges);
    fill(g->mutable_removed_vertices(), d.removedVertices);
    if (!d.positions.empty() || !d.vertexIds.empty() || !d.exact.empty()) {
        pb::VertexBlock* v = g->mutable_added_vertices();
        v->set_first_id(d.firstVertexId);
        fill(v->mutable_ids(), d.vertexIds);
        fill(v->mutable_positions(), d.positions);
        for (const std::string& x : d.exact)
            v->add_exact()->set_value(x);
    }
    if (!d.edgeEndpoints.empty() || !d.edgeIds.empty()) {
        pb::EdgeBlock* b = g->mutable_added_edges();
        b->set_first_id(d.firstEdgeId);
        fill(b->mutable_ids(), d.edgeIds);
        fill(b->mutable_endpoints(), d.edgeEndpoints);
    }
    if (!d.faceVertexIds.empty() || !d.faceSizes.empty() || d.uniformSize != 0) {
        pb::FaceBlock* f = g->mutable_added_faces();
        f->set_first_id(d.firstFaceId);
        fill(f->mutable_ids(), d.faceIds);
        f->set_uniform_size(d.uniformSize);
        fill(f->mutable_sizes(), d.faceSizes);
        fill(f->mutable_vertex_ids(), d.faceVertexIds);
        f->set_first_implicit_edge_id(d.firstImplicitEdgeId);
    }
    if (!d.movedIds.empty() || !d.movedPositions.empty()) {
        pb::VertexMoves* m = g->mutable_moved_vertices();
        fill(m->mutable_ids(), d.movedIds);
        fill(m->mutable_positions(), d.movedPositions);
    }
    if (d.colorKind != 0) {
        pb::ColorAttribute* c = g->add_colors();
        c->set_kind(static_cast<pb::ElementKind>(d.colorKind));
        fill(c->mutable_ids(), d.colorIds);
        fill(c->mutable_rgba(), d.colorRgba);
    }
    if (d.sizeKind != 0) {
        pb::SizeAttribute* s = g->add_sizes();
        s->set_kind(static_cast<pb::ElementKind>(d.sizeKind));
        fill(s->mutable_ids(), d.sizeIds);
        fill(s->mutable_values(), d.sizeValues);
    }
    if (d.labelKind != 0) {
        pb::LabelAttribute* l = g->add_labels();
        l->set_kind(static_cast<pb::ElementKind>(d.labelKind));
        fill(l->mutable_ids(), d.labelIds);
        for (const std::string& s : d.labels)
            l->add_labels(s);
    }
    return serialize(e);
}

std::string logFrame(std::uint32_t session, std::uint64_t seq, const std::string& text) {
    pb::Envelope e = envelope(session, seq);
    e.mutable_log()->set_level(pb::LOG_LEVEL_INFO);
    e.mutable_log()->set_text(text);
    return serialize(e);
}

std::string registerOperatorFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t op,
                                  const std::string& label) {
    pb::Envelope e = envelope(session, seq);
    pb::RegisterOperator* r = e.mutable_register_operator();
    r->set_op(op);
    r->set_menu(pb::MENU_ALGORITHM);
    r->set_label(label);
    r->set_kind(pb::OPERATOR_KIND_ALGORITHM);
    return serialize(e);
}

std::string queryFrame(std::uint32_t session, std::uint64_t seq, std::uint32_t query,
                       QueryKind kind) {
    pb::Envelope e = envelope(session, seq);
    pb::Query* q = e.mutable_query();
    q->set_query(query);
    switch (kind) {
        case QueryKind::Sync:
            q->mutable_sync();
            break;
        case QueryKind::WorldHash:
            q->mutable_world_hash();
            break;
        case QueryKind::Snapshot:
            q->mutable_snapshot();
            break;
        case QueryKind::Selection:
            q->mutable_selection();
            break;
        case QueryKind::Camera:
            q->mutable_camera();
            break;
    }
    return serialize(e);
}

Reply parseReply(const std::string& frame) {
    pb::Envelope e;
    Reply r;
    if (!e.ParseFromString(frame))
        return r;
    switch (e.body_case()) {
        case pb::Envelope::kWelcome:
            r.kind = Reply::Kind::Welcome;
            r.session = e.welcome().session();
            break;
        case pb::Envelope::kRefused:
            r.kind = Reply::Kind::Refused;
            r.text = e.refused().reason();
            break;
        case pb::Envelope::kError:
            r.kind = Reply::Kind::Error;
            r.errorCode = std::uint32_t(e.error().code());
            r.offendingSeq = e.error().offending_seq();
            r.text = e.error().message();
            break;
        case pb::Envelope::kQueryReply:
            r.kind = Reply::Kind::QueryReply;
            r.query = e.query_reply().query();
            r.text = e.query_reply().error();
            if (e.query_reply().has_world_hash())
                r.worldHash = e.query_reply().world_hash().hash();
            break;
        case pb::Envelope::kHeartbeat:
            r.kind = Reply::Kind::Heartbeat;
            break;
        case pb::Envelope::kEvent:
            r.kind = Reply::Kind::Event;
            break;
        default:
            r.kind = Reply::Kind::Other;
    }
    return r;
}

}  // namespace nb::harness
