// TestPeer: see test_peer.h.
#include "test_peer.h"

#include <zmq.hpp>

#include "graph_encoder.h"
#include "proto_convert.h"

namespace nb::test {

namespace pb = nubuck::v1;
using Clock = std::chrono::steady_clock;

namespace {

// A complete graph as one GraphDiff, the way a viewer answers a snapshot: explicit ids,
// explicit edges, and "" exact texts for vertices without exact coordinates.
void snapshotGraph(const Graph& g, pb::GraphDiff* out) {
    out->set_reset(true);
    auto* vb = out->mutable_added_vertices();
    bool anyExact = false;
    for (VertexId v : g.vertices())
        anyExact = anyExact || g.hasExactPosition(v);
    for (VertexId v : g.vertices()) {
        vb->add_ids(v.value());
        Vec3 p = g.position(v);
        for (double c : {p.x, p.y, p.z})
            vb->add_positions(c);
        if (!anyExact)
            continue;
        auto e = g.exactPosition(v);
        for (const Rational* r : {e ? &e->x : nullptr, e ? &e->y : nullptr, e ? &e->z : nullptr}) {
            vb->add_exact()->set_value(r ? r->text() : std::string());
        }
    }
    auto* eb = out->mutable_added_edges();
    for (EdgeId e : g.edges()) {
        eb->add_ids(e.value());
        for (VertexId v : g.endpoints(e))
            eb->add_endpoints(v.value());
    }
    auto* fb = out->mutable_added_faces();
    for (FaceId f : g.faces()) {
        fb->add_ids(f.value());
        fb->add_sizes(static_cast<std::uint32_t>(g.faceVertices(f).size()));
        for (VertexId v : g.faceVertices(f))
            fb->add_vertex_ids(v.value());
    }
}

}  // namespace

TestPeer::TestPeer(Options options)
    : _options(std::move(options)), _nextSession(_options.firstSession) {
    _thread = std::thread([&] {
        try {
            run();
        } catch (const std::exception& e) {
            std::lock_guard lock(_mutex);
            _state.errors.push_back(std::string("peer thread: ") + e.what());
        }
    });
    // Clients may connect before the bind: ZeroMQ retries, so no wait is needed here.
}

TestPeer::~TestPeer() {
    stop();
}

void TestPeer::stop() {
    {
        std::lock_guard lock(_mutex);
        _stop = true;
    }
    if (_thread.joinable())
        _thread.join();
}

TestPeer::State TestPeer::state() const {
    std::lock_guard lock(_mutex);
    return _state;
}

bool TestPeer::waitUntil(const std::function<bool(const State&)>& predicate,
                         std::chrono::milliseconds timeout) const {
    std::unique_lock lock(_mutex);
    return _changed.wait_for(lock, timeout, [&] { return predicate(_state); });
}

void TestPeer::forgetClients() {
    std::lock_guard lock(_mutex);
    _forget = true;
}

void TestPeer::sendEvent(const pb::Event& event) {
    std::lock_guard lock(_mutex);
    _outbox.push_back(event);
}

void TestPeer::send(const std::string& routingId, pb::Envelope envelope) {
    // Called on the peer thread only (the socket lives there).
    envelope.set_session(_sessionOf[routingId]);
    _lastSent[routingId] = Clock::now();
    _pendingSends.emplace_back(routingId, envelope.SerializeAsString());
}

void TestPeer::run() {
    zmq::context_t context(1);
    zmq::socket_t router(context, zmq::socket_type::router);
    router.set(zmq::sockopt::linger, 0);
    router.bind(_options.endpoint);
    while (true) {
        std::vector<pb::Event> outbox;
        {
            std::lock_guard lock(_mutex);
            if (_stop)
                break;
            outbox.swap(_outbox);
            if (_forget) {
                _forget = false;
                _instanceOf.clear();
                _sessionOf.clear();
                _state.clients.clear();
            }
        }
        for (auto& event : outbox) {
            if (_lastClient.empty())
                continue;
            pb::Envelope e;
            *e.mutable_event() = event;
            send(_lastClient, std::move(e));
        }
        if (_options.sendHeartbeats) {
            for (auto& [id, session] : _sessionOf) {
                if (Clock::now() - _lastSent[id] > std::chrono::milliseconds(1000)) {
                    pb::Envelope e;
                    e.mutable_heartbeat();
                    send(id, std::move(e));
                }
            }
        }
        for (auto& [id, bytes] : _pendingSends) {
            router.send(zmq::buffer(id), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
            router.send(zmq::buffer(bytes), zmq::send_flags::dontwait);
        }
        _pendingSends.clear();

        zmq::pollitem_t items[] = {{router.handle(), 0, ZMQ_POLLIN, 0}};
        zmq::poll(items, 1, std::chrono::milliseconds(20));
        if (!(items[0].revents & ZMQ_POLLIN))
            continue;
        zmq::message_t id, frame;
        while (router.recv(id, zmq::recv_flags::dontwait)) {
            if (!router.recv(frame, zmq::recv_flags::dontwait))
                break;
            pb::Envelope envelope;
            std::string routing(static_cast<const char*>(id.data()), id.size());
            if (!envelope.ParseFromArray(frame.data(), static_cast<int>(frame.size()))) {
                pb::Envelope e;
                e.mutable_error()->set_code(pb::ERROR_CODE_MALFORMED);
                send(routing, std::move(e));
                continue;
            }
            handle(routing, envelope, frame.size());
        }
    }
}

void TestPeer::handle(const std::string& routing, const pb::Envelope& envelope, std::size_t bytes) {
    std::unique_lock lock(_mutex);
    ++_state.frames;
    auto reply = [&](pb::Envelope e) {
        lock.unlock();
        send(routing, std::move(e));
        lock.lock();
    };
    if (envelope.has_hello()) {
        const pb::Hello& hello = envelope.hello();
        _state.hellos.push_back(hello);
        if (hello.protocol_major() != _options.protocolMajor) {
            pb::Envelope e;
            auto* r = e.mutable_refused();
            r->set_reason("protocol major " + std::to_string(hello.protocol_major()) +
                          " is not supported; this viewer speaks " +
                          std::to_string(_options.protocolMajor));
            r->set_protocol_major(_options.protocolMajor);
            reply(std::move(e));
        } else {
            _instanceOf[routing] = hello.client_instance();
            _sessionOf[routing] = _nextSession++;
            _lastClient = routing;
            if (hello.resync())
                _state.clients.erase(hello.client_instance());
            _state.clients[hello.client_instance()];
            pb::Envelope e;
            auto* w = e.mutable_welcome();
            w->set_session(_sessionOf[routing]);
            w->set_protocol_major(_options.protocolMajor);
            w->set_viewer_name("test peer");
            w->mutable_limits()->set_max_frame_bytes(64u << 20);
            w->mutable_limits()->set_heartbeat_interval_ms(1000);
            w->mutable_limits()->set_heartbeat_timeout_ms(3000);
            reply(std::move(e));
        }
        _changed.notify_all();
        return;
    }
    auto known = _instanceOf.find(routing);
    if (known == _instanceOf.end()) {
        pb::Envelope e;
        e.mutable_error()->set_code(pb::ERROR_CODE_NO_HANDSHAKE);
        e.mutable_error()->set_offending_seq(envelope.seq());
        e.mutable_error()->set_message("no handshake on this connection");
        reply(std::move(e));
        return;
    }
    ClientWorld& world = _state.clients[known->second];
    auto fail = [&](const std::string& message) {
        _state.errors.push_back(message);
        pb::Envelope e;
        e.mutable_error()->set_offending_seq(envelope.seq());
        e.mutable_error()->set_code(pb::ERROR_CODE_UNKNOWN_ID);
        e.mutable_error()->set_message(message);
        reply(std::move(e));
    };
    switch (envelope.body_case()) {
        case pb::Envelope::kHeartbeat:
            ++_state.heartbeats;
            break;
        case pb::Envelope::kGoodbye:
            ++_state.goodbyes;
            break;
        case pb::Envelope::kCreateMesh:
            world.meshes[envelope.create_mesh().mesh()].properties =
                detail::fromProto(envelope.create_mesh().properties());
            break;
        case pb::Envelope::kSetMeshProperties: {
            auto it = world.meshes.find(envelope.set_mesh_properties().mesh());
            if (it == world.meshes.end()) {
                fail("set_mesh_properties: unknown mesh");
                break;
            }
            it->second.properties.merge(
                detail::fromProto(envelope.set_mesh_properties().properties()));
            break;
        }
        case pb::Envelope::kCreateText:
            world.texts[envelope.create_text().text()] =
                detail::fromProto(envelope.create_text().properties());
            break;
        case pb::Envelope::kDestroyEntity: {
            const auto& ref = envelope.destroy_entity().entity();
            if (ref.kind() == pb::ENTITY_KIND_MESH)
                world.meshes.erase(ref.id());
            if (ref.kind() == pb::ENTITY_KIND_TEXT)
                world.texts.erase(ref.id());
            break;
        }
        case pb::Envelope::kGraphDiff: {
            ++_state.graphFrames;
            _state.graphBytes += bytes;
            auto it = world.meshes.find(envelope.graph_diff().mesh());
            if (it == world.meshes.end()) {
                fail("graph_diff: unknown mesh " + std::to_string(envelope.graph_diff().mesh()));
                break;
            }
            if (auto ok = detail::applyGraphDiff(it->second.graph, envelope.graph_diff()); !ok) {
                fail(ok.error().describe());
            }
            break;
        }
        case pb::Envelope::kLog:
            _state.logs.push_back(envelope.log().text());
            break;
        case pb::Envelope::kRegisterOperator:
            world.operators[envelope.register_operator().op()] =
                envelope.register_operator().label();
            break;
        case pb::Envelope::kDefinePanel:
            world.panels[envelope.define_panel().op()] = envelope.define_panel();
            break;
        case pb::Envelope::kQuery: {
            const pb::Query& q = envelope.query();
            pb::Envelope e;
            auto* r = e.mutable_query_reply();
            r->set_query(q.query());
            if (q.has_sync()) {
                r->set_synced_seq(envelope.seq());
            } else if (q.has_world_hash()) {
                std::uint64_t hash = 1469598103934665603ull;
                for (auto& [instance, w] : _state.clients) {
                    for (auto& [id, mesh] : w.meshes) {
                        hash = (hash ^ (id + 31 * mesh.graph.vertexCount())) * 1099511628211ull;
                    }
                }
                r->mutable_world_hash()->set_hash(hash);
                r->mutable_world_hash()->set_entity_count(
                    static_cast<std::uint32_t>(world.meshes.size()));
            } else if (q.has_snapshot()) {
                for (auto& [id, mesh] : world.meshes) {
                    auto* m = r->mutable_snapshot()->add_meshes();
                    m->set_mesh(id);
                    m->set_owner_connected(true);
                    detail::toProto(mesh.properties, m->mutable_properties());
                    snapshotGraph(mesh.graph, m->mutable_graph());
                }
            } else {
                r->set_error("this test peer does not answer that query");
            }
            reply(std::move(e));
            _state.other.push_back(envelope);
            break;
        }
        default:
            _state.other.push_back(envelope);
            break;
    }
    _changed.notify_all();
}

}  // namespace nb::test
