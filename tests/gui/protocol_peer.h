#pragma once
// A raw protocol v1 client for tests: a real ZeroMQ DEALER socket that speaks protobuf
// envelopes to the viewer core under test. The core lives in the same thread, so while
// the peer waits it runs `idle` (by default the Qt event loop, which pumps the core).

#include "nubuck/v1/envelope.pb.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <zmq.hpp>

#include <functional>
#include <optional>
#include <string>

namespace nb::viewer::testing {

class ProtocolPeer {
public:
    explicit ProtocolPeer(const std::string& endpoint, std::function<void()> idle = {})
        : _socket(_context, zmq::socket_type::dealer), _idle(std::move(idle)) {
        if (!_idle) {
            _idle = [] { QCoreApplication::processEvents(QEventLoop::AllEvents, 10); };
        }
        _socket.set(zmq::sockopt::linger, 0);
        _socket.connect(endpoint);
    }

    void send(nubuck::v1::Envelope envelope) {
        envelope.set_session(_session);
        envelope.set_seq(++_seq);
        const std::string bytes = envelope.SerializeAsString();
        _socket.send(zmq::buffer(bytes), zmq::send_flags::none);
    }

    /// Receives envelopes (running Qt events in between) until `accept` takes one, or
    /// `timeoutMs` passes. Heartbeats are answered and skipped.
    std::optional<nubuck::v1::Envelope> waitFor(
        const std::function<bool(const nubuck::v1::Envelope&)>& accept, int timeoutMs = 10000) {
        QElapsedTimer timer;
        timer.start();
        while (timer.elapsed() < timeoutMs) {
            _idle();
            zmq::message_t message;
            if (!_socket.recv(message, zmq::recv_flags::dontwait)) {
                zmq::pollitem_t item{_socket.handle(), 0, ZMQ_POLLIN, 0};
                zmq::poll(&item, 1, std::chrono::milliseconds(10));
                continue;
            }
            nubuck::v1::Envelope envelope;
            if (!envelope.ParseFromArray(message.data(), int(message.size()))) {
                continue;
            }
            if (envelope.has_heartbeat()) {
                nubuck::v1::Envelope beat;
                beat.mutable_heartbeat();
                send(beat);
                continue;
            }
            if (accept(envelope)) {
                return envelope;
            }
        }
        return std::nullopt;
    }

    /// Hello -> Welcome. Returns false when no Welcome came.
    bool handshake(const std::string& name, std::uint64_t instance) {
        nubuck::v1::Envelope hello;
        auto* body = hello.mutable_hello();
        body->set_protocol_major(1);
        body->set_client_name(name);
        body->set_client_instance(instance);
        send(hello);
        const auto welcome = waitFor([](const auto& e) { return e.has_welcome(); });
        if (!welcome) {
            return false;
        }
        _session = welcome->welcome().session();
        return true;
    }

    /// The next StepPermission event the peer receives, or nothing within `timeoutMs`.
    std::optional<nubuck::v1::StepPermission> waitForStepPermission(int timeoutMs = 10000) {
        const auto event = waitFor(
            [](const nubuck::v1::Envelope& e) {
                return e.has_event() && e.event().has_step_permission();
            },
            timeoutMs);
        if (!event) {
            return std::nullopt;
        }
        return event->event().step_permission();
    }

private:
    zmq::context_t _context;
    zmq::socket_t _socket;
    std::uint32_t _session = 0;
    std::uint64_t _seq = 0;
    std::function<void()> _idle;
};

/// A GraphDiff that makes mesh `mesh` a unit cube around the origin (reset; vertices 0-7,
/// six quads with implicit edges).
inline nubuck::v1::Envelope cubeGraphDiff(std::uint32_t mesh) {
    nubuck::v1::Envelope diff;
    auto* graph = diff.mutable_graph_diff();
    graph->set_mesh(mesh);
    graph->set_reset(true);
    const double positions[] = {-0.5, -0.5, -0.5, 0.5, -0.5, -0.5, 0.5, 0.5, -0.5, -0.5, 0.5, -0.5,
                                -0.5, -0.5, 0.5,  0.5, -0.5, 0.5,  0.5, 0.5, 0.5,  -0.5, 0.5, 0.5};
    for (double p : positions) {
        graph->mutable_added_vertices()->add_positions(p);
    }
    const std::uint32_t cycles[] = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                                    2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3};
    graph->mutable_added_faces()->set_uniform_size(4);
    for (std::uint32_t v : cycles) {
        graph->mutable_added_faces()->add_vertex_ids(v);
    }
    return diff;
}

/// Sends CreateMesh `mesh` named `name` and makes it the unit cube (cubeGraphDiff).
inline void sendCube(ProtocolPeer& peer, std::uint32_t mesh, const std::string& name) {
    nubuck::v1::Envelope create;
    create.mutable_create_mesh()->set_mesh(mesh);
    create.mutable_create_mesh()->mutable_properties()->set_name(name);
    peer.send(create);
    peer.send(cubeGraphDiff(mesh));
}

/// A StepCheckpoint the client waits at.
inline nubuck::v1::Envelope stepCheckpoint(std::uint32_t id, const std::string& phase,
                                           const std::string& description,
                                           std::uint32_t stepIndex) {
    nubuck::v1::Envelope envelope;
    auto* c = envelope.mutable_step_checkpoint();
    c->set_checkpoint(id);
    c->set_phase(phase);
    c->set_description(description);
    c->set_step_index(stepIndex);
    c->set_wait(true);
    return envelope;
}

/// A GraphDiff that moves vertex 0 of mesh `mesh` to (to, to, to).
inline nubuck::v1::Envelope moveVertexZero(std::uint32_t mesh, double to) {
    nubuck::v1::Envelope diff;
    auto* graph = diff.mutable_graph_diff();
    graph->set_mesh(mesh);
    graph->mutable_moved_vertices()->add_ids(0);
    for (int i = 0; i < 3; ++i) {
        graph->mutable_moved_vertices()->add_positions(to);
    }
    return diff;
}

}  // namespace nb::viewer::testing
