// detail::IoThread: handshake, send/receive, heartbeats, loss detection, re-send.
#include "io_thread.h"

#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <zmq.hpp>

namespace nb::detail {

namespace {

using Clock = std::chrono::steady_clock;

std::string monitorEndpoint() {
    static std::atomic<std::uint64_t> counter{0};
    return "inproc://nb-monitor-" + std::to_string(::getpid()) + "-" + std::to_string(++counter);
}

}  // namespace

// The loop's state; lives on the I/O thread's stack only.
struct IoThread::Impl {
    enum class Phase { Idle, Greeting, Connected, Refused };

    IoThread& owner;
    zmq::context_t context{1};
    std::unique_ptr<zmq::socket_t> dealer;
    std::unique_ptr<zmq::socket_t> monitor;
    Phase phase = Phase::Idle;
    bool helloSent = false;
    bool sendBlocked = false;  // the last send hit the high-water mark
    std::uint64_t seq = 0;
    std::uint32_t session = 0;
    std::uint64_t dropUpTo = 0;  // queued stateful frames up to this version are re-sent
    Clock::time_point helloSentAt{}, lastSent{}, lastReceived{};
    struct Body {
        std::string bytes;
        std::uint32_t request = 0;
    };
    std::deque<Body> backlog;          // re-send frames, sent before the queue
    std::deque<Body> pendingVolatile;  // volatile frames queued while not connected
    // (seq, request) of the requests sent on this connection, oldest first, so a viewer
    // error naming a seq can be routed to the request waiting for it.
    static constexpr std::size_t kRememberedRequests = 1024;
    std::deque<std::pair<std::uint64_t, std::uint32_t>> sentRequests;

    explicit Impl(IoThread& o) : owner(o) {}

    SessionChannel& channel() { return owner._channel; }
    const IoConfig& config() { return owner._config; }

    void openSocket() {
        dealer = std::make_unique<zmq::socket_t>(context, zmq::socket_type::dealer);
        dealer->set(zmq::sockopt::linger, 0);
        dealer->set(zmq::sockopt::immediate, 1);  // never queue frames for a peer not there
        dealer->set(zmq::sockopt::sndhwm, 1000);
        dealer->set(zmq::sockopt::rcvhwm, 1000);
        dealer->set(zmq::sockopt::reconnect_ivl, 100);
        dealer->set(zmq::sockopt::reconnect_ivl_max, 1000);
        if (!config().viewerKey.empty()) {
            // A viewer beyond loopback: encrypted, with a key pair of this session's own.
            char publicKey[41] = {}, secretKey[41] = {};
            zmq_curve_keypair(publicKey, secretKey);
            dealer->set(zmq::sockopt::curve_serverkey, config().viewerKey);
            dealer->set(zmq::sockopt::curve_publickey, std::string(publicKey));
            dealer->set(zmq::sockopt::curve_secretkey, std::string(secretKey));
        }
        std::string endpoint = monitorEndpoint();
        zmq_socket_monitor(dealer->handle(), endpoint.c_str(), ZMQ_EVENT_DISCONNECTED);
        monitor = std::make_unique<zmq::socket_t>(context, zmq::socket_type::pair);
        monitor->set(zmq::sockopt::linger, 0);
        monitor->connect(endpoint);
        dealer->connect(config().endpoint);
        phase = Phase::Greeting;
        helloSent = false;
        sendBlocked = false;
        seq = 0;
        session = 0;
        sentRequests.clear();
    }

    void closeSocket() {
        if (dealer) {
            zmq_socket_monitor(dealer->handle(), nullptr, 0);
            dealer->close();
            dealer.reset();
        }
        if (monitor) {
            monitor->close();
            monitor.reset();
        }
    }

    // Sends one body; false when the socket is full (the caller retries later).
    bool sendBody(const std::string& body, std::uint32_t request = 0) {
        auto* frame = new std::string(stampFrame(session, seq + 1, body));
        zmq::message_t message(
            frame->data(), frame->size(),
            [](void*, void* hint) { delete static_cast<std::string*>(hint); }, frame);
        std::size_t size = frame->size();
        try {
            if (!dealer->send(message, zmq::send_flags::dontwait)) {
                sendBlocked = true;
                return false;
            }
        } catch (const zmq::error_t&) {
            sendBlocked = true;
            return false;
        }
        ++seq;
        if (request != 0) {
            sentRequests.emplace_back(seq, request);
            if (sentRequests.size() > kRememberedRequests)
                sentRequests.pop_front();
        }
        sendBlocked = false;
        lastSent = Clock::now();
        channel().framesSent.fetch_add(1, std::memory_order_relaxed);
        channel().bytesSent.fetch_add(size, std::memory_order_relaxed);
        return true;
    }

    void lose(const char* why) {
        closeSocket();
        bool wasConnected = phase == Phase::Connected;
        phase = Phase::Idle;
        backlog.clear();
        channel().sessionNumber = 0;
        if (channel().state != ConnectionState::Closed)
            channel().state = ConnectionState::Connecting;
        if (wasConnected) {
            Notice notice;
            notice.kind = Notice::Kind::Lost;
            notice.error = Error{ErrorCode::NotConnected, why, {}, 0};
            notice.connection = channel().connects.load();
            channel().notify(std::move(notice));
        }
    }

    void onWelcome(const WelcomeMessage& w) {
        phase = Phase::Connected;
        session = w.session;
        channel().sessionNumber = w.session;
        channel().viewerProtocolMinor = w.protocolMinor;
        if (w.maxFrameBytes != 0) {
            channel().maxFrameBytes = std::min<std::uint32_t>(w.maxFrameBytes, kMaxFrameBytes);
        }
        {
            // Snapshot: everything up to `version` goes out now, queued frames of those
            // versions are dropped, later ones follow.
            std::lock_guard lock(owner._state.mutex);
            dropUpTo = owner._state.version;
            for (auto& frame : owner._state.encodeAll())
                backlog.push_back({std::move(frame), 0});
        }
        for (auto& frame : pendingVolatile)
            backlog.push_back(std::move(frame));
        pendingVolatile.clear();
        std::uint64_t connection = channel().connects.fetch_add(1) + 1;
        channel().state = ConnectionState::Connected;
        Notice notice;
        notice.kind = Notice::Kind::Connected;
        notice.connection = connection;
        channel().notify(std::move(notice));
    }

    void onFrame(const zmq::message_t& message) {
        channel().framesReceived.fetch_add(1, std::memory_order_relaxed);
        lastReceived = Clock::now();
        auto decoded = decodeIncoming(
            std::string_view(static_cast<const char*>(message.data()), message.size()));
        if (!decoded) {
            Notice notice;
            notice.kind = Notice::Kind::Error;
            notice.error = decoded.error();
            channel().notify(std::move(notice));
            return;
        }
        IncomingMessage& m = decoded.value();
        if (auto* w = std::get_if<WelcomeMessage>(&m)) {
            if (phase == Phase::Greeting)
                onWelcome(*w);
            return;
        }
        if (auto* r = std::get_if<RefusedMessage>(&m)) {
            closeSocket();
            phase = Phase::Refused;
            Notice notice;
            notice.kind = Notice::Kind::Refused;
            notice.error =
                Error{ErrorCode::Refused,
                      "the viewer refused this client (client protocol " +
                          std::to_string(kProtocolMajor) + "." + std::to_string(kProtocolMinor) +
                          ", viewer protocol " + std::to_string(r->protocolMajor) + "." +
                          std::to_string(r->protocolMinor) + "): " + r->reason,
                      {},
                      0};
            {
                std::lock_guard lock(channel().mutex);
                channel().refusedError = notice.error;
            }
            channel().state = ConnectionState::Refused;
            channel().notify(std::move(notice));
            return;
        }
        if (std::holds_alternative<HeartbeatMessage>(m))
            return;
        if (std::holds_alternative<GoodbyeMessage>(m)) {
            lose("the viewer said goodbye");
            return;
        }
        if (auto* e = std::get_if<ViewerErrorMessage>(&m)) {
            if (e->noHandshake) {
                // The viewer does not know this connection: it restarted. Handshake again.
                lose("the viewer lost this connection (no handshake)");
                return;
            }
            auto sent = std::find_if(sentRequests.begin(), sentRequests.end(), [&](auto& entry) {
                return entry.first == e->error.offendingSeq;
            });
            if (sent != sentRequests.end())
                e->request = sent->second;
        }
        Notice notice;
        notice.kind = Notice::Kind::Message;
        notice.message = std::make_unique<IncomingMessage>(std::move(m));
        channel().notify(std::move(notice));
    }

    // Takes queued frames: sends them when connected, otherwise keeps volatile ones
    // (bounded) and drops stateful ones (a re-send covers them).
    void pumpQueue() {
        while (true) {
            if (phase == Phase::Connected) {
                while (!backlog.empty()) {
                    if (!sendBody(backlog.front().bytes, backlog.front().request))
                        return;
                    backlog.pop_front();
                }
            }
            OutgoingFrame frame;
            {
                std::lock_guard lock(channel().mutex);
                if (channel().toIo.empty())
                    return;
                frame = std::move(channel().toIo.front());
                channel().toIo.pop_front();
                channel().toIoBytes -= frame.body.size();
            }
            channel().toIoSpace.notify_all();
            bool stateful = frame.kind == OutgoingFrame::Kind::Stateful;
            if (phase == Phase::Connected) {
                if (stateful && frame.version <= dropUpTo)
                    continue;
                backlog.push_back({std::move(frame.body), frame.request});
            } else if (!stateful && phase != Phase::Refused) {
                pendingVolatile.push_back({std::move(frame.body), frame.request});
                if (pendingVolatile.size() > SessionChannel::kMaxQueuedFrames) {
                    pendingVolatile.pop_front();
                }
            }
        }
    }

    void run() {
        std::string hello;
        while (true) {
            {
                std::lock_guard lock(channel().mutex);
                if (channel().stopRequested)
                    break;
            }
            auto now = Clock::now();
            if (phase == Phase::Idle && (config().reconnect || channel().connects == 0)) {
                openSocket();
                hello = encodeHello(config().clientName, config().instance, config().role,
                                    channel().connects > 0, config().accessToken);
            }
            if (phase == Phase::Greeting && !helloSent && sendBody(hello)) {
                helloSent = true;
                helloSentAt = now;
                lastReceived = now;
            }
            if (phase == Phase::Greeting && helloSent &&
                now - helloSentAt > config().heartbeatTimeout) {
                lose("no Welcome from the viewer");
                continue;
            }
            pumpQueue();
            if (phase == Phase::Connected) {
                const auto patience =
                    std::max(config().heartbeatTimeout,
                             std::chrono::milliseconds(channel().patienceMs.load()));
                if (now - lastReceived > patience) {
                    lose("heartbeat timeout: the viewer stopped answering");
                    continue;
                }
                if (now - lastSent >= config().heartbeatInterval)
                    sendBody(encodeHeartbeat());
            }

            zmq::pollitem_t items[3] = {
                {nullptr, owner._wakeFd, ZMQ_POLLIN, 0}, {nullptr, 0, 0, 0}, {nullptr, 0, 0, 0}};
            int count = 1;
            if (dealer) {
                short events = ZMQ_POLLIN;
                if (sendBlocked || (phase == Phase::Greeting && !helloSent))
                    events |= ZMQ_POLLOUT;
                items[count++] = {dealer->handle(), 0, events, 0};
                items[count++] = {monitor->handle(), 0, ZMQ_POLLIN, 0};
            }
            auto timeout = std::chrono::milliseconds(100);
            if (phase == Phase::Connected) {
                auto untilBeat = std::chrono::duration_cast<std::chrono::milliseconds>(
                    lastSent + config().heartbeatInterval - now);
                timeout = std::clamp(untilBeat, std::chrono::milliseconds(1), timeout);
            }
            try {
                zmq::poll(items, count, timeout);
            } catch (const zmq::error_t& e) {
                if (e.num() == ETERM)
                    break;
                if (e.num() != EINTR)
                    break;
            }
            if (items[0].revents & ZMQ_POLLIN) {
                std::uint64_t value;
                [[maybe_unused]] auto n = ::read(owner._wakeFd, &value, sizeof value);
            }
            if (dealer && (items[2].revents & ZMQ_POLLIN)) {
                bool disconnected = false;
                zmq::message_t event;
                while (monitor->recv(event, zmq::recv_flags::dontwait)) {
                    if (event.size() >= 2 && *static_cast<const std::uint16_t*>(event.data()) ==
                                                 ZMQ_EVENT_DISCONNECTED) {
                        disconnected = true;
                    }
                    while (event.more() && monitor->recv(event, zmq::recv_flags::dontwait)) {
                    }
                }
                if (disconnected && helloSent) {
                    lose("the connection to the viewer closed");
                    continue;
                }
            }
            if (dealer && (items[1].revents & ZMQ_POLLIN)) {
                zmq::message_t message;
                while (dealer && dealer->recv(message, zmq::recv_flags::dontwait)) {
                    onFrame(message);
                }
            }
        }
        if (phase == Phase::Connected && dealer) {
            std::string reason;
            {
                std::lock_guard lock(channel().mutex);
                reason = channel().goodbyeReason;
            }
            sendBody(encodeGoodbye(reason));
        }
        closeSocket();
    }
};

IoThread::IoThread(SessionChannel& channel, SessionState& state, IoConfig config)
    : _channel(channel), _state(state), _config(std::move(config)) {
    _wakeFd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (_wakeFd < 0)
        throw Exception(Error{ErrorCode::Internal, "eventfd failed", {}, 0});
    _thread = std::thread([this] { run(); });
}

IoThread::~IoThread() {
    stop();
    if (_wakeFd >= 0)
        ::close(_wakeFd);
}

void IoThread::wake() {
    std::uint64_t one = 1;
    [[maybe_unused]] auto n = ::write(_wakeFd, &one, sizeof one);
}

void IoThread::stop() {
    {
        std::lock_guard lock(_channel.mutex);
        _channel.stopRequested = true;
    }
    _channel.toIoSpace.notify_all();
    wake();
    if (_thread.joinable())
        _thread.join();
}

void IoThread::run() {
    Impl impl(*this);
    impl.run();
}

}  // namespace nb::detail
