// detail::IoThread: the thread that owns the session's ZeroMQ socket.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <thread>

#include "session_channel.h"
#include "session_state.h"

namespace nb::detail {

struct IoConfig {
    std::string endpoint;
    std::string clientName;
    ClientRole role = ClientRole::Client;
    ClientInstance instance = 0;
    std::chrono::milliseconds heartbeatInterval{1000};
    std::chrono::milliseconds heartbeatTimeout{3000};
    bool reconnect = true;
    std::string accessToken;
    std::string viewerKey;  // Z85; non-empty: CURVE to the viewer
};

/// Owns the DEALER socket (ZeroMQ sockets are never shared between threads). It
/// handshakes (Hello / Welcome or Refused), sends queued frames stamped with the session
/// number and a per-connection seq, sends heartbeats, and notices a lost viewer by
/// heartbeat timeout, by the socket monitor's disconnect event, or by a "no handshake"
/// error. Then it opens a fresh socket, handshakes again with resync and re-sends the
/// whole SessionState before anything queued after it. The user's thread wakes it
/// through an eventfd; it reports back through SessionChannel::toUser.
class IoThread {
public:
    IoThread(SessionChannel& channel, SessionState& state, IoConfig config);
    ~IoThread();
    IoThread(const IoThread&) = delete;
    IoThread& operator=(const IoThread&) = delete;

    /// Called by the user's thread after queueing frames or requesting stop.
    void wake();
    /// Sends Goodbye if connected, closes the socket (linger 0) and joins.
    void stop();

private:
    struct Impl;
    void run();

    SessionChannel& _channel;
    SessionState& _state;
    IoConfig _config;
    int _wakeFd = -1;
    std::thread _thread;
};

}  // namespace nb::detail
