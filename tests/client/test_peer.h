// TestPeer: a small viewer stand-in that speaks protocol v1 over a real ZeroMQ ROUTER.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "nb/graph.h"
#include "nb/mesh_properties.h"
#include "nb/text_properties.h"
#include "nubuck/v1/envelope.pb.h"

namespace nb::test {

/// Binds a ROUTER at `endpoint` on its own thread and plays the viewer's side of
/// PROTOCOL.md: handshake (Welcome, or Refused for another major version), "no
/// handshake" errors, heartbeats, resync (drops the client's entities), entities,
/// graph diffs applied with the viewer's rules, logs, operators, panels, and answers to
/// sync / world-hash / snapshot queries. Tests inspect what it applied and inject events.
class TestPeer {
public:
    struct Options {
        std::string endpoint;
        std::uint32_t protocolMajor = 1;
        bool sendHeartbeats = true;
        std::uint32_t firstSession = 1;
    };

    struct Mesh {
        MeshProperties properties;
        Graph graph;
    };
    /// What the peer holds for one client instance.
    struct ClientWorld {
        std::map<std::uint32_t, Mesh> meshes;
        std::map<std::uint32_t, TextProperties> texts;
        std::map<std::uint32_t, std::string> operators;  // id -> label
        std::map<std::uint32_t, nubuck::v1::DefinePanel> panels;
    };
    struct State {
        std::map<std::uint64_t, ClientWorld> clients;  // by client instance
        std::vector<std::string> logs;
        std::vector<nubuck::v1::Hello> hellos;
        std::vector<std::string> errors;  // diffs the peer could not apply
        std::size_t graphFrames = 0;
        std::size_t graphBytes = 0;
        std::size_t heartbeats = 0;
        std::size_t goodbyes = 0;
        std::size_t frames = 0;
        std::vector<nubuck::v1::Envelope> other;  // checkpoints, animations, queries, ...
    };

    explicit TestPeer(Options options);
    ~TestPeer();
    TestPeer(const TestPeer&) = delete;
    TestPeer& operator=(const TestPeer&) = delete;

    /// Closes the socket at once (a dead viewer). Idempotent.
    void stop();

    State state() const;
    /// Waits until `predicate(state)` holds; false on timeout.
    bool waitUntil(const std::function<bool(const State&)>& predicate,
                   std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) const;
    /// Forgets every handshake, as a restarted viewer would (without closing the socket):
    /// the next client frame gets ERROR_CODE_NO_HANDSHAKE.
    void forgetClients();
    /// Sends an event to the client that handshook last.
    void sendEvent(const nubuck::v1::Event& event);

private:
    void run();
    void handle(const std::string& routingId, const nubuck::v1::Envelope& envelope,
                std::size_t bytes);
    void send(const std::string& routingId, nubuck::v1::Envelope envelope);

    Options _options;
    mutable std::mutex _mutex;
    mutable std::condition_variable _changed;
    State _state;
    std::map<std::string, std::uint64_t> _instanceOf;  // routing id -> client instance
    std::map<std::string, std::uint32_t> _sessionOf;
    std::map<std::string, std::chrono::steady_clock::time_point> _lastSent;
    std::string _lastClient;
    std::vector<nubuck::v1::Event> _outbox;
    std::vector<std::pair<std::string, std::string>> _pendingSends;  // peer thread only
    std::uint32_t _nextSession;
    bool _stop = false;
    bool _forget = false;
    std::thread _thread;
};

}  // namespace nb::test
