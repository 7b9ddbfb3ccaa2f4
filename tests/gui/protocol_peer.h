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

private:
    zmq::context_t _context;
    zmq::socket_t _socket;
    std::uint32_t _session = 0;
    std::uint64_t _seq = 0;
    std::function<void()> _idle;
};

}  // namespace nb::viewer::testing
