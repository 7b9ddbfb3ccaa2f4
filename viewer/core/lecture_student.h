#pragma once
// A student's side of a lecture (`nubuck --join ADDRESS`): connects out to a presenter or
// a relay, subscribes to its numbered updates first, then asks for a snapshot, applies
// it and the updates after its number (the Clone pattern), and keeps the world an exact,
// read-only copy: same ids, owners and world hash. A gap, a duplicate, an update out of
// order, an update that does not apply, a new lecture or a silence of three seconds makes
// it resync from a fresh snapshot; the world shown never holds half of one.
//
// Optionally forwards every update frame it takes in (a relay re-publishes them). All
// methods on the world's thread.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "viewer/core/lecture_keys.h"
#include "viewer/world/host_requests.h"
#include "viewer/world/result.h"
#include "viewer/world/world.h"

namespace zmq {
class context_t;
}  // namespace zmq

namespace nb::viewer {

enum class LectureState : std::uint8_t { Connecting, Syncing, Live, Reconnecting };
const char* lectureStateName(LectureState state);

struct LectureStatus {
    LectureState state = LectureState::Connecting;
    std::string presenter;
    std::uint64_t lecture = 0;
    std::uint64_t sequence = 0;  // the last update applied
    std::uint64_t behind = 0;    // updates the presenter announced beyond it
    double silentSecs = 0.0;     // since the last frame from the presenter
    std::uint64_t resyncs = 0;   // snapshots applied after the first
    std::uint64_t updatesApplied = 0;
};

struct JoinOptions {
    JoinAddress address;
    CurveKeyPair keys;  // the student's; empty = derived from address.secret, else fresh
    // Where update frames are read from instead of address.endpoint (a relay's capture
    // of its proxy); empty = connect to the endpoint.
    std::string updatesFrom;
    // The ZeroMQ context to use (where `updatesFrom` is an inproc endpoint); nullptr = its own.
    zmq::context_t* context = nullptr;
    std::chrono::milliseconds silenceTimeout{3000};
    std::size_t maxBufferedUpdates = 200000;  // while a snapshot is on its way
    std::string tracePath;  // set: the time each update was applied (lecture_trace.h)
};

class LectureStudent {
public:
    LectureStudent(World& world, JoinOptions options);
    ~LectureStudent();
    LectureStudent(const LectureStudent&) = delete;
    LectureStudent& operator=(const LectureStudent&) = delete;

    // Subscribes to the presenter's updates and asks for a snapshot. Fails with a reason.
    Result<> start();
    // The fd to watch (ZMQ_FD of the update socket, edge-triggered); snapshot replies are
    // read by processIncoming() and tick() as well.
    std::vector<int> pollFds() const;
    // Takes in what arrived. Returns true when the world changed.
    bool processIncoming(std::chrono::steady_clock::time_point now);
    // Timeouts (silence, a snapshot that does not come). Returns true when the world changed.
    bool tick(std::chrono::steady_clock::time_point now);

    LectureStatus status() const;
    // The presenter's camera, when it changed since the last call.
    std::optional<CameraState> takeCamera();
    std::optional<CameraState> camera() const;
    // The presenter's cursor, as last published.
    PointerState pointer() const;
    std::vector<std::string> takeLog();
    // Every update frame taken in while live (for a relay); called before it is applied.
    void setForward(std::function<void(const std::string&)> forward);

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

}  // namespace nb::viewer
