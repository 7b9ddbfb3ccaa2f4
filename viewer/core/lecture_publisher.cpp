#include "viewer/core/lecture_publisher.h"

#include <random>

#include <zmq.hpp>

#include "viewer/core/lecture_guard.h"
#include "viewer/core/lecture_trace.h"
#include "viewer/net/lecture_codec.h"

namespace nb::viewer {

namespace {

std::uint64_t randomLecture() {
    std::random_device device;
    std::uint64_t value = 0;
    while (value == 0)
        value = (std::uint64_t(device()) << 32) ^ device();
    return value;
}

}  // namespace

class LecturePublisher::Impl {
public:
    Impl(World& w, LectureOptions o)
        : world(w), options(std::move(o)), encoder(randomLecture(), w) {}

    World& world;
    LectureOptions options;
    net::LectureEncoder encoder;
    zmq::context_t context{1};
    std::unique_ptr<LectureGuard> guard;
    std::unique_ptr<LectureTrace> trace;
    std::optional<zmq::socket_t> updates;
    std::optional<zmq::socket_t> snapshots;
    std::optional<CameraState> camera;
    PointerState pointer;
    std::chrono::steady_clock::time_point lastSent{};
    std::uint64_t served = 0;
    bool started = false;

    void send(std::chrono::steady_clock::time_point now) {
        std::vector<std::string> frames = encoder.takeUpdates();
        std::uint64_t sequence = encoder.sequence() - frames.size();  // the frames' numbers follow
        for (const std::string& f : frames) {
            // Published is when the frame is handed to the socket: taken before the send, so
            // a student on this machine can never have applied it earlier.
            if (trace)
                trace->record(++sequence, std::chrono::steady_clock::now());
            // A PUB never blocks: a student whose queue is full loses this one and resyncs.
            updates->send(zmq::buffer(f), zmq::send_flags::dontwait);
        }
        if (!frames.empty())
            lastSent = now;
    }
};

LecturePublisher::LecturePublisher(World& world, LectureOptions options)
    : _impl(std::make_unique<Impl>(world, std::move(options))) {}

LecturePublisher::~LecturePublisher() {
    if (_impl->started)
        _impl->world.removeJournal(&_impl->encoder);
    _impl->updates.reset();
    _impl->snapshots.reset();
    _impl->guard.reset();
}

Result<> LecturePublisher::start() {
    Impl& p = *_impl;
    const auto snapshotEndpoint = snapshotEndpointOf(p.options.endpoint);
    if (!snapshotEndpoint) {
        return Failure{
            "a lecture endpoint is tcp://HOST:PORT with a numeric port (snapshots use "
            "PORT + 1), not '" +
            p.options.endpoint + "'"};
    }
    std::string error;
    if (!p.options.tracePath.empty() &&
        !(p.trace = LectureTrace::open(p.options.tracePath, &error)))
        return Failure{std::move(error)};
    if (p.options.keys.secretKey.empty())
        p.options.keys = generateCurveKeyPair();
    LectureGuardOptions guard;
    guard.allowlistPath = p.options.allowlistPath;
    guard.who = "lecture";
    if (p.options.useSecret) {
        if (p.options.secret.empty())
            p.options.secret = generateCurveKeyPair().secretKey;
        guard.allowedKey = curvePublicKeyOf(p.options.secret).value_or("");
    }
    try {
        p.guard = std::make_unique<LectureGuard>(p.context, guard);  // before any bind
        auto curveServer = [&](zmq::socket_t& s) {
            s.set(zmq::sockopt::linger, 0);
            s.set(zmq::sockopt::curve_server, true);
            s.set(zmq::sockopt::curve_secretkey, p.options.keys.secretKey);
            s.set(zmq::sockopt::zap_domain, "nubuck-lecture");
        };
        p.updates.emplace(p.context, zmq::socket_type::pub);
        curveServer(*p.updates);
        p.updates->set(zmq::sockopt::sndhwm, p.options.highWaterMark);
        // Students only subscribe (and handshake): nothing they send is large.
        p.updates->set(zmq::sockopt::maxmsgsize, std::int64_t(4096));
        p.guard->watch(*p.updates, "update");
        p.updates->bind(p.options.endpoint);
        p.snapshots.emplace(p.context, zmq::socket_type::router);
        curveServer(*p.snapshots);
        p.snapshots->set(zmq::sockopt::router_mandatory, false);
        p.snapshots->set(zmq::sockopt::maxmsgsize, std::int64_t(4096));  // requests are tiny
        p.snapshots->set(zmq::sockopt::sndhwm, 16);
        p.guard->watch(*p.snapshots, "snapshot");
        p.snapshots->bind(*snapshotEndpoint);
    } catch (const zmq::error_t& e) {
        p.updates.reset();
        p.snapshots.reset();
        return Failure{"cannot publish the lecture on " + p.options.endpoint + ": " + e.what()};
    }
    p.world.addJournal(&p.encoder);
    p.started = true;
    return {};
}

std::string LecturePublisher::joinLine() const {
    JoinAddress a;
    a.endpoint = _impl->options.endpoint;
    a.serverKey = _impl->options.keys.publicKey;
    if (_impl->options.useSecret)
        a.secret = _impl->options.secret;
    return formatJoinAddress(a);
}

int LecturePublisher::pollFd() const {
    return _impl->snapshots ? int(_impl->snapshots->get(zmq::sockopt::fd)) : -1;
}

void LecturePublisher::processIncoming() {
    Impl& p = *_impl;
    if (!p.snapshots)
        return;
    // Every request waiting now gets the same snapshot, encoded once: a class joining at
    // the same moment costs one encoding, and a flood of requests no more than that.
    std::vector<zmq::message_t> requesters;
    while (requesters.size() < 256) {
        zmq::message_t identity, request;
        if (!p.snapshots->recv(identity, zmq::recv_flags::dontwait))
            break;
        bool wellFormed = identity.more() && p.snapshots->recv(request, zmq::recv_flags::dontwait);
        while (wellFormed && request.more()) {  // more parts than a request has: drained
            wellFormed = false;
            zmq::message_t part;
            while (p.snapshots->recv(part, zmq::recv_flags::dontwait) && part.more()) {
            }
        }
        if (!wellFormed)
            continue;
        const auto* bytes = static_cast<const std::uint8_t*>(request.data());
        if (net::LectureDecoder::parseSnapshotRequest({bytes, request.size()}))
            requesters.push_back(std::move(identity));
    }
    if (requesters.empty())
        return;
    // Everything applied so far goes out first, so the snapshot's number is current.
    p.send(std::chrono::steady_clock::now());
    const std::string bytes =
        net::encodeLectureSnapshot(p.world, p.encoder.lecture(), p.encoder.sequence(), 0, p.camera,
                                   p.options.presenterName, p.pointer);
    zmq::message_t reply(bytes.data(), bytes.size());
    for (zmq::message_t& identity : requesters) {
        zmq::message_t shared;
        shared.copy(reply);  // reference-counted: one copy of the snapshot for the class
        p.snapshots->send(identity, zmq::send_flags::sndmore | zmq::send_flags::dontwait);
        p.snapshots->send(shared, zmq::send_flags::dontwait);
        ++p.served;
    }
}

void LecturePublisher::flush(std::chrono::steady_clock::time_point now) {
    Impl& p = *_impl;
    if (!p.updates)
        return;
    p.send(now);
    if (now - p.lastSent >= std::chrono::seconds(1)) {
        const std::string beat = p.encoder.heartbeat();
        p.updates->send(zmq::buffer(beat), zmq::send_flags::dontwait);
        p.lastSent = now;
    }
}

void LecturePublisher::setCamera(const CameraState& camera) {
    Impl& p = *_impl;
    const bool same = p.camera && p.camera->eye == camera.eye &&
                      p.camera->target == camera.target && p.camera->up == camera.up &&
                      p.camera->fovYDegrees == camera.fovYDegrees &&
                      p.camera->orthographic == camera.orthographic;
    if (same || !p.started)
        return;
    p.camera = camera;
    p.encoder.camera(camera);
}

void LecturePublisher::setPointer(const PointerState& pointer) {
    Impl& p = *_impl;
    if (!p.started || p.pointer == pointer)
        return;
    p.pointer = pointer;
    p.encoder.pointer(pointer);
}

std::vector<std::string> LecturePublisher::takeLog() {
    return _impl->guard ? _impl->guard->takeLog() : std::vector<std::string>{};
}

std::uint64_t LecturePublisher::sequence() const {
    return _impl->encoder.sequence();
}

std::uint64_t LecturePublisher::snapshotsServed() const {
    return _impl->served;
}

LectureGuard* LecturePublisher::guard() {
    return _impl->guard.get();
}

}  // namespace nb::viewer
