#pragma once
// A protocol peer for tests: a real ZeroMQ DEALER socket that sends real nubuck.v1
// frames to a viewer (in-process ViewerCore or the nubuck process) and reads its replies.
// Also builders for the common messages.

#include <zmq.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nubuck/v1/envelope.pb.h"

namespace nb::test {

namespace pb = nubuck::v1;
using namespace std::chrono_literals;

// A fresh directory for ipc:// endpoints, removed at the end of the test.
class TempDir {
public:
    TempDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "nbtest-XXXXXX").string();
        if (!::mkdtemp(pattern.data()))
            std::abort();
        _path = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(_path, ec);
    }
    const std::filesystem::path& path() const { return _path; }
    std::string endpoint(const std::string& name = "v") const {
        return "ipc://" + (_path / name).string();
    }

private:
    std::filesystem::path _path;
};

class TestPeer {
public:
    // `pump` runs the viewer while the peer waits (an in-process core's processIncoming);
    // empty for a viewer in another process.
    TestPeer(zmq::context_t& context, const std::string& endpoint, std::function<void()> pump = {})
        : _socket(context, zmq::socket_type::dealer), _pump(std::move(pump)) {
        _socket.set(zmq::sockopt::linger, 0);
        _socket.connect(endpoint);
    }

    std::uint32_t session() const { return _session; }
    std::uint64_t lastSeq() const { return _seq; }

    // Sends an envelope with this peer's session and the next sequence number.
    std::uint64_t send(pb::Envelope envelope) {
        envelope.set_session(_session);
        envelope.set_seq(++_seq);
        sendRaw(envelope.SerializeAsString());
        return _seq;
    }

    void sendRaw(const std::string& bytes) {
        _socket.send(zmq::buffer(bytes), zmq::send_flags::none);
        if (_pump)
            _pump();
    }

    // Waits for the next frame (any kind) up to `timeout`.
    std::optional<pb::Envelope> receive(std::chrono::milliseconds timeout = 5000ms) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < deadline) {
            if (_pump)
                _pump();
            zmq::pollitem_t item{_socket.handle(), 0, ZMQ_POLLIN, 0};
            zmq::poll(&item, 1, std::chrono::milliseconds(_pump ? 5 : 50));
            if (item.revents & ZMQ_POLLIN) {
                zmq::message_t message;
                if (!_socket.recv(message))
                    continue;
                pb::Envelope envelope;
                if (!envelope.ParseFromArray(message.data(), int(message.size())))
                    return std::nullopt;
                return envelope;
            }
        }
        return std::nullopt;
    }

    // Waits for a frame whose body matches, skipping heartbeats.
    std::optional<pb::Envelope> receiveBody(pb::Envelope::BodyCase body,
                                            std::chrono::milliseconds timeout = 5000ms) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < deadline) {
            auto envelope = receive(std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now()));
            if (!envelope)
                return std::nullopt;
            if (envelope->body_case() == body)
                return envelope;
            if (envelope->body_case() != pb::Envelope::kHeartbeat)
                _skipped.push_back(*envelope);
        }
        return std::nullopt;
    }

    // The oldest frame with this body: one skipped earlier (e.g. an event that came while
    // a query waited for its reply), else the next one to arrive.
    std::optional<pb::Envelope> nextBody(pb::Envelope::BodyCase body,
                                         std::chrono::milliseconds timeout = 5000ms) {
        auto it = std::find_if(_skipped.begin(), _skipped.end(),
                               [&](const pb::Envelope& e) { return e.body_case() == body; });
        if (it == _skipped.end())
            return receiveBody(body, timeout);
        pb::Envelope envelope = std::move(*it);
        _skipped.erase(it);
        return envelope;
    }

    // Handshakes; returns the Welcome (or nothing when refused / no answer).
    std::optional<pb::Welcome> hello(const std::string& name, std::uint64_t instance,
                                     bool resync = false, std::uint32_t major = 1,
                                     const std::string& accessToken = {}) {
        pb::Envelope envelope;
        pb::Hello* h = envelope.mutable_hello();
        h->set_protocol_major(major);
        h->set_protocol_minor(0);
        h->set_client_name(name);
        h->set_client_instance(instance);
        h->set_role(pb::PEER_ROLE_CLIENT);
        h->set_resync(resync);
        h->set_access_token(accessToken);
        _session = 0;
        _seq = 0;
        send(envelope);
        auto reply = receive();
        if (!reply || reply->body_case() != pb::Envelope::kWelcome) {
            _lastHelloReply = reply;
            return std::nullopt;
        }
        _session = reply->welcome().session();
        return reply->welcome();
    }
    const std::optional<pb::Envelope>& lastHelloReply() const { return _lastHelloReply; }

    // Sends a query and waits for its reply.
    std::optional<pb::QueryReply> query(pb::Query q) {
        q.set_query(++_queryNumber);
        pb::Envelope envelope;
        *envelope.mutable_query() = q;
        send(envelope);
        const auto deadline = std::chrono::steady_clock::now() + 10s;
        while (std::chrono::steady_clock::now() < deadline) {
            auto reply = receiveBody(pb::Envelope::kQueryReply, 10s);
            if (!reply)
                return std::nullopt;
            if (reply->query_reply().query() == _queryNumber)
                return reply->query_reply();
        }
        return std::nullopt;
    }

    // Waits until the viewer has applied everything sent so far.
    bool sync() {
        pb::Query q;
        q.mutable_sync();
        auto reply = query(q);
        return reply && reply->synced_seq() == _seq;
    }

    std::optional<std::uint64_t> worldHash() {
        pb::Query q;
        q.mutable_world_hash();
        auto reply = query(q);
        if (!reply || !reply->has_world_hash())
            return std::nullopt;
        return reply->world_hash().hash();
    }

    std::optional<pb::Snapshot> snapshot() {
        pb::Query q;
        q.mutable_snapshot();
        auto reply = query(q);
        if (!reply || !reply->has_snapshot())
            return std::nullopt;
        return reply->snapshot();
    }

    // Sends and expects an Error naming this frame; returns it.
    std::optional<pb::Error> expectError(pb::Envelope envelope) {
        const std::uint64_t seq = send(std::move(envelope));
        auto reply = receiveBody(pb::Envelope::kError);
        if (!reply || reply->error().offending_seq() != seq)
            return std::nullopt;
        return reply->error();
    }

    // Frames skipped by receiveBody() (other than heartbeats), oldest first.
    std::vector<pb::Envelope>& skipped() { return _skipped; }

    zmq::socket_t& socket() { return _socket; }

private:
    zmq::socket_t _socket;
    std::function<void()> _pump;
    std::uint32_t _session = 0;
    std::uint64_t _seq = 0;
    std::uint32_t _queryNumber = 0;
    std::optional<pb::Envelope> _lastHelloReply;
    std::vector<pb::Envelope> _skipped;
};

// --- Message builders ---------------------------------------------------------------------

inline pb::Envelope createMesh(std::uint32_t mesh, const std::string& name = "") {
    pb::Envelope e;
    e.mutable_create_mesh()->set_mesh(mesh);
    if (!name.empty())
        e.mutable_create_mesh()->mutable_properties()->set_name(name);
    return e;
}

// A tetrahedron: vertices first_id.., four triangular faces, edges implied (6).
inline pb::Envelope tetrahedron(std::uint32_t mesh, std::uint32_t firstVertex = 0,
                                std::uint32_t firstFace = 0, std::uint32_t firstEdge = 0) {
    pb::Envelope e;
    pb::GraphDiff* d = e.mutable_graph_diff();
    d->set_mesh(mesh);
    d->set_reset(true);
    pb::VertexBlock* v = d->mutable_added_vertices();
    v->set_first_id(firstVertex);
    for (double c : {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0})
        v->add_positions(c);
    pb::FaceBlock* f = d->mutable_added_faces();
    f->set_first_id(firstFace);
    f->set_uniform_size(3);
    f->set_first_implicit_edge_id(firstEdge);
    for (std::uint32_t i : {0u, 2u, 1u, 0u, 1u, 3u, 0u, 3u, 2u, 1u, 2u, 3u}) {
        f->add_vertex_ids(firstVertex + i);
    }
    return e;
}

inline pb::Envelope moveVertex(std::uint32_t mesh, std::uint32_t vertex, double x, double y,
                               double z) {
    pb::Envelope e;
    pb::GraphDiff* d = e.mutable_graph_diff();
    d->set_mesh(mesh);
    d->mutable_moved_vertices()->add_ids(vertex);
    for (double c : {x, y, z})
        d->mutable_moved_vertices()->add_positions(c);
    return e;
}

}  // namespace nb::test
