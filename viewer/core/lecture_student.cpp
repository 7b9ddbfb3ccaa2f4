#include "viewer/core/lecture_student.h"

#include <deque>
#include <random>

#include <zmq.hpp>

#include "viewer/core/lecture_trace.h"
#include "viewer/net/lecture_codec.h"

namespace nb::viewer {

const char* lectureStateName(LectureState state) {
    switch (state) {
        case LectureState::Connecting:
            return "connecting";
        case LectureState::Syncing:
            return "syncing";
        case LectureState::Live:
            return "live";
        case LectureState::Reconnecting:
            return "reconnecting";
    }
    return "?";
}

class LectureStudent::Impl {
public:
    using Clock = std::chrono::steady_clock;

    Impl(World& w, JoinOptions o)
        : world(w),
          options(std::move(o)),
          context(options.context ? *options.context : ownContext) {}

    World& world;
    JoinOptions options;
    zmq::context_t ownContext{1};
    zmq::context_t& context;
    std::optional<zmq::socket_t> updates;
    std::optional<zmq::socket_t> snapshots;
    std::string snapshotEndpoint;
    net::LectureDecoder decoder;
    LectureStatus status;
    std::optional<CameraState> camera;
    bool cameraChanged = false;
    PointerState pointer;
    std::deque<std::string> buffered;  // updates that came while the snapshot is on its way
    std::uint64_t request = 0;
    std::uint64_t snapshotSequence = 0;  // of the snapshot applied last
    bool waitingSnapshot = false;
    bool firstSnapshot = true;
    Clock::time_point requestedAt{};
    Clock::time_point lastHeard{};
    std::vector<std::string> log;
    std::function<void(const std::string&)> forward;
    std::unique_ptr<LectureTrace> trace;

    void say(std::string line) { log.push_back("lecture: " + std::move(line)); }

    void configureClient(zmq::socket_t& s) {
        s.set(zmq::sockopt::linger, 0);
        if (!options.address.serverKey.empty()) {
            s.set(zmq::sockopt::curve_serverkey, options.address.serverKey);
            s.set(zmq::sockopt::curve_publickey, options.keys.publicKey);
            s.set(zmq::sockopt::curve_secretkey, options.keys.secretKey);
        }
    }

    // A new DEALER for each request: a reply to an abandoned request can never arrive
    // on the new one (the Lazy Pirate way).
    void requestSnapshot(Clock::time_point now) {
        snapshots.emplace(context, zmq::socket_type::dealer);
        configureClient(*snapshots);
        snapshots->set(zmq::sockopt::rcvhwm, 4);
        snapshots->connect(snapshotEndpoint);
        const std::string frame = net::LectureDecoder::snapshotRequest(++request);
        snapshots->send(zmq::buffer(frame), zmq::send_flags::dontwait);
        waitingSnapshot = true;
        requestedAt = now;
        buffered.clear();
        if (status.state == LectureState::Live)
            status.state = LectureState::Syncing;
    }

    void resync(Clock::time_point now, const std::string& why) {
        say("resync: " + why);
        requestSnapshot(now);
    }

    // Applies one update frame in order; false when the student must resync.
    bool applyFrame(const std::string& frame, bool* changed) {
        net::LectureUpdateHeader h;
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(frame.data());
        if (auto e = decoder.parseUpdate({bytes, frame.size()}, &h)) {
            say("dropped a bad update: " + e->message);
            return false;
        }
        if (h.lecture != 0 && h.lecture != status.lecture) {
            say("a new lecture started");
            return false;
        }
        if (h.heartbeat) {
            if (h.sequence > status.sequence) {
                status.behind = h.sequence - status.sequence;
                say("the presenter is at update " + std::to_string(h.sequence) +
                    ", this student at " + std::to_string(status.sequence) + " (lost updates)");
                return false;
            }
            status.behind = 0;
            return true;
        }
        if (h.sequence <= snapshotSequence) {
            return true;  // late, and in the snapshot already (the Clone pattern drops it)
        }
        if (h.sequence <= status.sequence) {
            say("update " + std::to_string(h.sequence) + " came again or out of order (at " +
                std::to_string(status.sequence) + ")");
            return false;
        }
        if (h.sequence != status.sequence + 1) {
            say("updates " + std::to_string(status.sequence + 1) + " to " +
                std::to_string(h.sequence - 1) + " were lost");
            return false;
        }
        if (forward)
            forward(frame);
        net::LectureSideEffects effects;
        if (auto e = decoder.applyUpdate(world, &effects)) {
            say("update " + std::to_string(h.sequence) + " does not apply: " + e->field + ": " +
                e->message);
            return false;
        }
        status.sequence = h.sequence;
        ++status.updatesApplied;
        if (trace)
            trace->record(h.sequence, Clock::now());
        if (effects.camera) {
            camera = effects.camera;
            cameraChanged = true;
        } else if (effects.pointer) {
            pointer = *effects.pointer;
        } else {
            *changed = true;
        }
        return true;
    }

    bool takeSnapshot(Clock::time_point now) {
        bool changed = false;
        zmq::message_t reply;
        while (snapshots && snapshots->recv(reply, zmq::recv_flags::dontwait)) {
            if (!waitingSnapshot)
                continue;
            net::LectureSnapshotInfo info;
            const auto* bytes = static_cast<const std::uint8_t*>(reply.data());
            const std::uint64_t before = world.revision();
            auto e = decoder.applySnapshot({bytes, reply.size()}, world, &info);
            changed = changed || world.revision() != before;
            if (e) {
                say("no snapshot: " + e->message);
                waitingSnapshot = false;
                requestedAt = now;  // tick() asks again in a moment
                continue;
            }
            waitingSnapshot = false;
            status.lecture = info.lecture;
            status.sequence = info.sequence;
            snapshotSequence = info.sequence;
            status.presenter = info.presenter;
            status.behind = 0;
            if (!firstSnapshot)
                ++status.resyncs;
            firstSnapshot = false;
            if (info.camera) {
                camera = info.camera;
                cameraChanged = true;
            }
            if (info.pointer)
                pointer = *info.pointer;
            status.state = LectureState::Live;
            say("in step with '" + info.presenter + "' at update " + std::to_string(info.sequence));
            std::deque<std::string> later;
            later.swap(buffered);
            for (const std::string& f : later) {
                net::LectureUpdateHeader h;
                const auto* b = reinterpret_cast<const std::uint8_t*>(f.data());
                if (decoder.parseUpdate({b, f.size()}, &h) ||
                    (h.lecture != 0 && h.lecture != status.lecture) ||
                    h.sequence <= status.sequence) {
                    continue;  // in the snapshot already, or of an older lecture
                }
                if (!applyFrame(f, &changed)) {
                    resync(now, "the updates after the snapshot do not follow it");
                    break;
                }
            }
        }
        return changed;
    }
};

LectureStudent::LectureStudent(World& world, JoinOptions options)
    : _impl(std::make_unique<Impl>(world, std::move(options))) {}
LectureStudent::~LectureStudent() {
    _impl->updates.reset();
    _impl->snapshots.reset();
}

Result<> LectureStudent::start() {
    Impl& s = *_impl;
    const auto snapshotEndpoint = snapshotEndpointOf(s.options.address.endpoint);
    if (!snapshotEndpoint) {
        return Failure{"cannot join '" + s.options.address.endpoint +
                       "': tcp://HOST:PORT expected"};
    }
    s.snapshotEndpoint = *snapshotEndpoint;
    std::string error;
    if (!s.options.tracePath.empty() &&
        !(s.trace = LectureTrace::open(s.options.tracePath, &error)))
        return Failure{std::move(error)};
    if (s.options.keys.secretKey.empty()) {
        if (!s.options.address.secret.empty()) {
            s.options.keys.secretKey = s.options.address.secret;
            s.options.keys.publicKey = curvePublicKeyOf(s.options.address.secret).value_or("");
        } else {
            s.options.keys = generateCurveKeyPair();
        }
    }
    try {
        s.updates.emplace(s.context, zmq::socket_type::sub);
        s.updates->set(zmq::sockopt::linger, 0);
        s.updates->set(zmq::sockopt::rcvhwm, 100000);
        if (s.options.updatesFrom.empty()) {
            s.configureClient(*s.updates);
            s.updates->set(zmq::sockopt::subscribe, "");
            s.updates->connect(s.options.address.endpoint);
        } else {
            s.updates->set(zmq::sockopt::subscribe, "");
            s.updates->connect(s.options.updatesFrom);
        }
    } catch (const zmq::error_t& e) {
        return Failure{"cannot join " + s.options.address.endpoint + ": " + e.what()};
    }
    s.status.state = LectureState::Connecting;
    const auto now = Impl::Clock::now();
    s.lastHeard = now;
    // Subscribed first, then the snapshot: no update between the two is lost.
    s.requestSnapshot(now);
    s.status.state = LectureState::Connecting;
    return {};
}

std::vector<int> LectureStudent::pollFds() const {
    std::vector<int> fds;
    if (_impl->updates)
        fds.push_back(int(_impl->updates->get(zmq::sockopt::fd)));
    return fds;
}

bool LectureStudent::processIncoming(std::chrono::steady_clock::time_point now) {
    Impl& s = *_impl;
    bool changed = s.takeSnapshot(now);
    zmq::message_t frame;
    while (s.updates && s.updates->recv(frame, zmq::recv_flags::dontwait)) {
        s.lastHeard = now;
        if (s.status.state == LectureState::Reconnecting) {
            s.say("the presenter is back");
            s.resync(now, "after a silence");
            s.status.state = LectureState::Syncing;  // once: the frames after it wait for it
        }
        std::string bytes(static_cast<const char*>(frame.data()), frame.size());
        if (s.waitingSnapshot || s.status.state != LectureState::Live) {
            if (s.buffered.size() >= s.options.maxBufferedUpdates) {
                s.buffered.clear();
                s.resync(now, "too many updates while waiting for the snapshot");
            }
            s.buffered.push_back(std::move(bytes));
            continue;
        }
        if (!s.applyFrame(bytes, &changed)) {
            s.resync(now, "out of step");
        }
    }
    changed = s.takeSnapshot(now) || changed;
    return changed;
}

bool LectureStudent::tick(std::chrono::steady_clock::time_point now) {
    Impl& s = *_impl;
    bool changed = processIncoming(now);
    s.status.silentSecs = std::chrono::duration<double>(now - s.lastHeard).count();
    if (now - s.lastHeard > s.options.silenceTimeout && s.status.state == LectureState::Live) {
        s.status.state = LectureState::Reconnecting;
        s.say("no word from the presenter for " + std::to_string(int(s.status.silentSecs)) +
              " s: reconnecting");
    }
    const auto retry = std::chrono::milliseconds(s.waitingSnapshot ? 3000 : 500);
    if (s.status.state != LectureState::Live && now - s.requestedAt > retry &&
        s.status.state != LectureState::Reconnecting) {
        s.requestSnapshot(now);
    }
    if (s.status.state == LectureState::Reconnecting &&
        now - s.requestedAt > std::chrono::seconds(3)) {
        s.requestSnapshot(now);  // stays "reconnecting" until the presenter answers
    }
    return changed;
}

LectureStatus LectureStudent::status() const {
    return _impl->status;
}

std::optional<CameraState> LectureStudent::takeCamera() {
    if (!_impl->cameraChanged)
        return std::nullopt;
    _impl->cameraChanged = false;
    return _impl->camera;
}

std::optional<CameraState> LectureStudent::camera() const {
    return _impl->camera;
}

PointerState LectureStudent::pointer() const {
    return _impl->pointer;
}

std::vector<std::string> LectureStudent::takeLog() {
    std::vector<std::string> out;
    out.swap(_impl->log);
    return out;
}

void LectureStudent::setForward(std::function<void(const std::string&)> forward) {
    _impl->forward = std::move(forward);
}

}  // namespace nb::viewer
