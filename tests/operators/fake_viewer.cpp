#include "fake_viewer.h"

namespace nb::ops::test {

FakeViewer::FakeViewer(const std::string& endpoint)
    : _context(1), _socket(_context, zmq::socket_type::router) {
    _socket.set(zmq::sockopt::linger, 0);
    _socket.bind(endpoint);
}

void FakeViewer::send(pb::Envelope envelope) {
    envelope.set_session(7);
    envelope.set_seq(++_seq);
    const std::string body = envelope.SerializeAsString();
    _socket.send(zmq::buffer(_peer), zmq::send_flags::sndmore);
    _socket.send(zmq::buffer(body), zmq::send_flags::none);
    _lastSent = std::chrono::steady_clock::now();
}

void FakeViewer::sendEvent(const pb::Event& event) {
    pb::Envelope e;
    *e.mutable_event() = event;
    send(std::move(e));
}

void FakeViewer::handle(const pb::Envelope& envelope) {
    if (envelope.has_hello()) {
        pb::Envelope w;
        w.mutable_welcome()->set_session(7);
        w.mutable_welcome()->set_protocol_major(1);
        w.mutable_welcome()->set_viewer_name("fake viewer");
        send(std::move(w));
    } else if (envelope.has_query()) {
        pb::Envelope r;
        auto* reply = r.mutable_query_reply();
        reply->set_query(envelope.query().query());
        if (envelope.query().has_selection()) {
            *reply->mutable_selection() = selection();
        } else if (envelope.query().has_snapshot()) {
            *reply->mutable_snapshot() = snapshot();
        } else if (envelope.query().has_sync()) {
            reply->set_synced_seq(envelope.seq());
        } else {
            reply->set_error("not supported by the fake viewer");
        }
        send(std::move(r));
    }
}

std::optional<pb::Envelope> FakeViewer::waitFor(
    const std::function<bool(const pb::Envelope&)>& match, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        if (!_peer.empty() &&
            std::chrono::steady_clock::now() - _lastSent > std::chrono::milliseconds(500)) {
            pb::Envelope h;
            h.mutable_heartbeat();
            send(std::move(h));
        }
        zmq::pollitem_t item{static_cast<void*>(_socket), 0, ZMQ_POLLIN, 0};
        zmq::poll(&item, 1, std::chrono::milliseconds(50));
        if (!(item.revents & ZMQ_POLLIN)) {
            continue;
        }
        zmq::message_t id, body;
        if (!_socket.recv(id) || !_socket.recv(body)) {
            continue;
        }
        _peer = id.to_string();
        pb::Envelope envelope;
        if (!envelope.ParseFromArray(body.data(), static_cast<int>(body.size()))) {
            continue;
        }
        handle(envelope);
        received.push_back(envelope);
        if (match(envelope)) {
            return envelope;
        }
    }
    return std::nullopt;
}

}  // namespace nb::ops::test
