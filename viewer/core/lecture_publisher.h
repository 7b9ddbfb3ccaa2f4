#pragma once
// The presenter's side of a lecture (`nubuck --lecture tcp://0.0.0.0:PORT`): the world's
// journal numbers every applied change and publishes it on a PUB socket bound at PORT;
// a ROUTER socket at PORT + 1 answers snapshot requests with the world after the last
// published number (the ZeroMQ guide's Clone pattern). Both are CURVE servers with the
// presenter's key pair, and a LectureGuard (ZAP) decides which student keys may join.
//
// The audience costs the presenter one encoding per change: fan-out happens in
// ZeroMQ's I/O thread of the lecture's own context, and a slow student only fills its
// own bounded queue (the PUB drops for it; it sees the gap and resyncs). All methods on
// the world's thread.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "viewer/core/lecture_keys.h"
#include "viewer/world/host_requests.h"
#include "viewer/world/result.h"
#include "viewer/world/world.h"

namespace nb::viewer {

class LectureGuard;

struct LectureOptions {
    std::string endpoint;       // tcp://HOST:PORT; snapshots on PORT + 1
    CurveKeyPair keys;          // the presenter's; empty = a fresh pair for this run
    std::string allowlistPath;  // student public keys; empty = the lecture secret only
    std::string secret;         // the lecture secret (a client secret key); empty = fresh
    bool useSecret = true;      // false: only allowlisted keys may join
    std::string presenterName = "nubuck";
    int highWaterMark = 10000;  // updates queued per student before it falls behind
    std::string tracePath;      // set: each update's publication time (lecture_trace.h)
};

class LecturePublisher {
public:
    LecturePublisher(World& world, LectureOptions options);
    ~LecturePublisher();
    LecturePublisher(const LecturePublisher&) = delete;
    LecturePublisher& operator=(const LecturePublisher&) = delete;

    // Binds both sockets and becomes the world's journal. Fails with a reason.
    Result<> start();
    // The line students join with (endpoint, presenter key, and the secret when used).
    std::string joinLine() const;
    // The snapshot socket's ZMQ_FD (edge-triggered: call processIncoming()).
    int pollFd() const;
    // Answers waiting snapshot requests (sending the updates made before them first).
    void processIncoming();
    // Sends the updates made since the last call; a heartbeat after a quiet second.
    void flush(std::chrono::steady_clock::time_point now);
    // Publishes the camera (and pointer) when they differ from the last ones.
    void setCamera(const CameraState& camera);
    void setPointer(const PointerState& pointer);
    // Log lines since the last call (refused students, allowlist reloads).
    std::vector<std::string> takeLog();
    std::uint64_t sequence() const;
    std::uint64_t snapshotsServed() const;
    // Who may join (for joins that do not use ZeroMQ: browsers); null before start().
    LectureGuard* guard();

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

}  // namespace nb::viewer
