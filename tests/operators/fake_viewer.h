#pragma once

// A minimal viewer for host tests: a real ZeroMQ ROUTER socket speaking protocol v1
// directly (handshake, heartbeats, queries answered by the test), so the operator host's
// lifecycle is tested over the wire without the Qt viewer. This file is the tests' wire
// codec: protobuf types appear here and in the tests that drive it, nowhere else.

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "nubuck/v1/envelope.pb.h"

namespace nb::ops::test {

namespace pb = ::nubuck::v1;

class FakeViewer {
public:
    /// Binds a ROUTER socket at `endpoint` (an ipc:// path in a private folder).
    explicit FakeViewer(const std::string& endpoint);

    /// Answers selection and snapshot queries (the defaults answer an empty world).
    std::function<pb::Selection()> selection = [] { return pb::Selection(); };
    std::function<pb::Snapshot()> snapshot = [] { return pb::Snapshot(); };

    /// Receives until an envelope matching `match` arrives (handling the handshake,
    /// heartbeats and queries on the way; everything received is kept in `received`).
    /// Returns nothing after `timeout`.
    std::optional<pb::Envelope> waitFor(
        const std::function<bool(const pb::Envelope&)>& match,
        std::chrono::milliseconds timeout = std::chrono::seconds(20));

    /// Sends an event to the connected client. Expects a completed handshake.
    void sendEvent(const pb::Event& event);

    std::vector<pb::Envelope> received;

private:
    void send(pb::Envelope envelope);
    void handle(const pb::Envelope& envelope);

    zmq::context_t _context;
    zmq::socket_t _socket;
    std::string _peer;
    std::uint64_t _seq = 0;
    std::chrono::steady_clock::time_point _lastSent;
};

}  // namespace nb::ops::test
