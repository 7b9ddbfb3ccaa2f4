// detail::SessionCore: queues, waits, event dispatch and connecting.
#include "session_core.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "viewer_launcher.h"

namespace nb::detail {

namespace {

using Clock = std::chrono::steady_clock;

ClientInstance randomInstance() {
    std::random_device device;
    std::uint64_t value = 0;
    while (value == 0) {
        value = (static_cast<std::uint64_t>(device()) << 32) ^ device() ^
                static_cast<std::uint64_t>(Clock::now().time_since_epoch().count());
    }
    return value;
}

// Set by the first session that takes the file named by NUBUCK_RECORD. The environment
// itself is only read: changing it would race with every thread that reads it.
std::atomic<bool> environmentRecordingTaken{false};

// The file this session records into: ConnectOptions::recordPath, else NUBUCK_RECORD for
// the first session of the process that reads it (later sessions must not write into the
// same file), else none.
std::string recordingPath(const ConnectOptions& options) {
    if (!options.recordPath.empty())
        return options.recordPath;
    if (!options.recordFromEnvironment)
        return {};
    const char* env = std::getenv("NUBUCK_RECORD");
    if (env == nullptr || *env == '\0' || environmentRecordingTaken.exchange(true))
        return {};
    return env;
}

std::string millis(std::chrono::milliseconds ms) {
    return std::to_string(ms.count()) + " ms";
}

}  // namespace

SessionCore::SessionCore(ConnectOptions options)
    : _options(std::move(options)),
      _endpoint(resolveEndpoint(_options)),
      _instance(randomInstance()),
      _errorHandler(_options.errorHandler) {
    IoConfig config{_endpoint,          _options.clientName,          _options.role,
                    _instance,          _options.heartbeatInterval,   _options.heartbeatTimeout,
                    _options.reconnect, resolveAccessToken(_options), resolveViewerKey(_options)};
    const std::string record = recordingPath(_options);
    _io = std::make_unique<IoThread>(_channel, _state, std::move(config));
    if (!record.empty()) {
        auto writer = RecordingWriter::create(record, _options.clientName);
        if (writer) {
            _recorder = std::move(writer).value();
        } else {
            report(writer.error());  // the session works on, unrecorded
        }
    }
}

SessionCore::~SessionCore() {
    close();
}

void SessionCore::close() {
    if (_closed)
        return;
    _closed = true;
    _io->stop();
    _channel.state = ConnectionState::Closed;
}

void SessionCore::setErrorHandler(std::function<void(const Error&)> handler) {
    _errorHandler = std::move(handler);
}

void SessionCore::report(const Error& error) {
    if (_errorHandler) {
        _errorHandler(error);
    } else {
        std::fprintf(stderr, "nubuck: %s\n", error.describe().c_str());
    }
}

void SessionCore::reportTo(SessionCore* core, const Error& error) {
    if (core) {
        core->report(error);
    } else {
        std::fprintf(stderr, "nubuck: %s\n", error.describe().c_str());
    }
}

Error SessionCore::closedError() {
    return Error{ErrorCode::Closed, "the session is closed (or was never connected)", {}, 0};
}

Result<void> SessionCore::checkSize(std::size_t bodyBytes, const char* what) const {
    std::size_t limit = _channel.maxFrameBytes.load();
    if (bodyBytes + kFrameHeaderBytes > limit) {
        return Error{ErrorCode::FrameTooLarge,
                     std::string(what) + " would be a frame of " +
                         std::to_string(bodyBytes + kFrameHeaderBytes) +
                         " bytes, over the frame limit of " + std::to_string(limit) +
                         " bytes; nothing was sent",
                     {},
                     0};
    }
    return {};
}

void SessionCore::push(OutgoingFrame frame) {
    if (_recorder) {
        _recorder->write(frame.body);
    }
    {
        std::unique_lock lock(_channel.mutex);
        // Backpressure: wait while the I/O thread is behind (it drains the queue at once
        // when no viewer is connected, so this never waits for a dead viewer for long).
        _channel.toIoSpace.wait(lock, [&] {
            return _channel.stopRequested ||
                   (_channel.toIo.size() < SessionChannel::kMaxQueuedFrames &&
                    _channel.toIoBytes < SessionChannel::kMaxQueuedBytes);
        });
        _channel.toIoBytes += frame.body.size();
        _channel.toIo.push_back(std::move(frame));
    }
    _io->wake();
}

void SessionCore::pushStateful(std::uint64_t version, std::string body) {
    push(OutgoingFrame{OutgoingFrame::Kind::Stateful, version, std::move(body)});
}

void SessionCore::pushVolatile(std::string body) {
    push(OutgoingFrame{OutgoingFrame::Kind::Volatile, 0, std::move(body)});
}

HandlerId SessionCore::addHandler(AnyHandler handler,
                                  std::optional<std::pair<OperatorId, WidgetId>> widget) {
    HandlerId id{_nextHandler++};
    _handlers.push_back({id, std::move(handler), widget});
    return id;
}

void SessionCore::removeHandler(HandlerId id) {
    std::erase_if(_handlers, [&](const HandlerEntry& h) { return h.id == id; });
}

std::size_t SessionCore::dispatch(Notice& notice) {
    switch (notice.kind) {
        case Notice::Kind::Connected:
        case Notice::Kind::Lost:
            return 0;
        case Notice::Kind::Refused:
        case Notice::Kind::Error:
            report(notice.error);
            return 1;
        case Notice::Kind::Message:
            break;
    }
    IncomingMessage& message = *notice.message;
    if (auto* e = std::get_if<ViewerErrorMessage>(&message)) {
        report(e->error);
        return 1;
    }
    auto* event = std::get_if<EventMessage>(&message);
    if (!event)
        return 0;  // a stale query reply
    if (auto* w = std::get_if<WidgetEvent>(event)) {
        // Remember what the user set, so a re-sent panel shows it.
        std::lock_guard lock(_state.mutex);
        _state.applyWidgetValue(w->op.value(), w->widget.value(),
                                WidgetUpdate{w->value, {}, {}, {}, {}});
    }
    // Handlers may add or remove handlers: call a copy.
    auto handlers = _handlers;
    std::visit(
        [&](const auto& ev) {
            using E = std::decay_t<decltype(ev)>;
            for (auto& entry : handlers) {
                auto* fn = std::get_if<std::function<void(const E&)>>(&entry.handler);
                if (!fn || !*fn)
                    continue;
                if constexpr (std::is_same_v<E, WidgetEvent>) {
                    if (entry.widget &&
                        (entry.widget->first != ev.op || entry.widget->second != ev.widget)) {
                        continue;
                    }
                }
                (*fn)(ev);
            }
        },
        *event);
    return 1;
}

std::size_t SessionCore::processEvents(std::chrono::milliseconds timeout) {
    auto deadline = Clock::now() + timeout;
    std::size_t delivered = 0;
    bool first = true;
    while (true) {
        Notice notice;
        {
            std::unique_lock lock(_channel.mutex);
            if (first) {
                _channel.toUserReady.wait_until(lock, deadline,
                                                [&] { return !_channel.toUser.empty(); });
            }
            if (_channel.toUser.empty())
                break;
            notice = std::move(_channel.toUser.front());
            _channel.toUser.pop_front();
        }
        std::size_t n = dispatch(notice);
        delivered += n;
        if (n > 0)
            first = false;
        if (!first && Clock::now() > deadline + std::chrono::milliseconds(50))
            break;
    }
    return delivered;
}

Result<Notice> SessionCore::request(std::string body, const Matcher& match,
                                    std::optional<std::chrono::milliseconds> timeout,
                                    const char* what) {
    if (_connectFailure && _channel.state != ConnectionState::Connected) {
        Error e = *_connectFailure;
        e.message = std::string("no ") + what + ": not connected (" + e.message + ")";
        return e;
    }
    auto deadline = timeout ? Clock::now() + *timeout : Clock::time_point::max();
    std::uint32_t tag = nextRequest++;
    // The connection the request goes out on; 0 while none is up (the I/O thread keeps
    // the request and sends it after the next handshake).
    std::uint64_t connection =
        _channel.state == ConnectionState::Connected ? _channel.connects.load() : 0;
    push(OutgoingFrame{OutgoingFrame::Kind::Volatile, 0, std::move(body), tag});
    while (true) {
        Notice notice;
        {
            std::unique_lock lock(_channel.mutex);
            bool ready = _channel.toUserReady.wait_until(lock, deadline,
                                                         [&] { return !_channel.toUser.empty(); });
            if (!ready) {
                std::string text = std::string("no ") + what;
                if (timeout)
                    text += " within " + millis(*timeout);
                if (_channel.state != ConnectionState::Connected)
                    text += " (no viewer connected)";
                return Error{ErrorCode::Timeout, text, {}, 0};
            }
            notice = std::move(_channel.toUser.front());
            _channel.toUser.pop_front();
        }
        if (match(notice))
            return notice;
        switch (notice.kind) {
            case Notice::Kind::Connected:
                if (connection == 0)
                    connection = notice.connection;
                break;
            case Notice::Kind::Lost:
                if (connection != 0 && notice.connection == connection) {
                    Error lost = notice.error;
                    lost.message = std::string(
                                       "the connection to the viewer was lost while "
                                       "waiting for ") +
                                   what + ": " + lost.message;
                    return lost;
                }
                break;
            case Notice::Kind::Refused:
                dispatch(notice);
                return _channel.refusedError;
            case Notice::Kind::Message:
                if (auto* e = std::get_if<ViewerErrorMessage>(notice.message.get());
                    e && e->request == tag) {
                    return e->error;
                }
                break;
            case Notice::Kind::Error:
                break;
        }
        dispatch(notice);
    }
}

Result<QueryReplyMessage> SessionCore::query(QueryKind kind, const ScreenshotRequest& screenshot,
                                             std::span<const EntityRef> entities,
                                             const VideoRequest& video) {
    if (_closed)
        return closedError();
    std::uint32_t id = nextQuery++;
    std::string body = encodeQuery(id, kind, screenshot, entities, video);
    if (auto ok = checkSize(body.size(), "the query"); !ok)
        return ok.error();
    // A screenshot or a video may keep the viewer busy past the heartbeat timeout (a
    // software renderer, a large view, many frames): wait for it as long as for the reply.
    struct Patience {
        SessionChannel& channel;
        bool on;
        ~Patience() {
            if (on)
                channel.patienceMs = 0;
        }
    } patience{_channel, kind == QueryKind::Screenshot || kind == QueryKind::Video};
    const std::chrono::milliseconds timeout =
        kind == QueryKind::Video ? kVideoPatience : _options.requestTimeout;
    if (patience.on)
        _channel.patienceMs = timeout.count();
    auto notice = request(
        std::move(body),
        [&](Notice& n) {
            if (n.kind != Notice::Kind::Message)
                return false;
            auto* r = std::get_if<QueryReplyMessage>(n.message.get());
            return r && r->query == id;
        },
        timeout, "reply to the query");
    if (!notice)
        return notice.error();
    auto reply = std::get<QueryReplyMessage>(std::move(*notice.value().message));
    if (!reply.error.empty())
        return Error{ErrorCode::ViewerError, reply.error, "query", 0};
    return reply;
}

Result<void> SessionCore::waitForConnection(std::chrono::milliseconds timeout) {
    auto deadline = Clock::now() + timeout;
    while (true) {
        if (_channel.state == ConnectionState::Connected)
            return {};
        if (_channel.state == ConnectionState::Refused) {
            std::lock_guard lock(_channel.mutex);
            return _channel.refusedError;
        }
        Notice notice;
        {
            std::unique_lock lock(_channel.mutex);
            bool ready = _channel.toUserReady.wait_until(lock, deadline,
                                                         [&] { return !_channel.toUser.empty(); });
            if (!ready) {
                return Error{ErrorCode::Timeout,
                             "no viewer answered at " + _endpoint + " within " + millis(timeout),
                             {},
                             0};
            }
            notice = std::move(_channel.toUser.front());
            _channel.toUser.pop_front();
        }
        // Status notices are answered by the loop; the refusal is returned, not reported.
        if (notice.kind == Notice::Kind::Message || notice.kind == Notice::Kind::Error) {
            dispatch(notice);
        }
    }
}

std::pair<std::unique_ptr<SessionCore>, std::optional<Error>> SessionCore::connect(
    ConnectOptions options) {
    auto core = std::make_unique<SessionCore>(std::move(options));
    std::optional<Error> error = core->connectOnce();
    if (error && error->code != ErrorCode::Refused)
        core->_connectFailure = error;
    return {std::move(core), error};
}

std::optional<Error> SessionCore::connectOnce() {
    const ConnectOptions& o = _options;
    // A malformed key would only show as a viewer that never answers.
    if (auto problem = viewerKeyProblem(o))
        return problem;
    if (!o.waitForViewer)
        return std::nullopt;
    auto probe = o.spawnViewer ? std::min(o.connectTimeout, std::chrono::milliseconds(1000))
                               : o.connectTimeout;
    auto ok = waitForConnection(probe);
    if (ok || ok.error().code == ErrorCode::Refused) {
        return ok ? std::nullopt : std::optional<Error>(ok.error());
    }
    if (!o.spawnViewer) {
        Error e = ok.error();
        e.message +=
            " (start `nubuck`, point NUBUCK_VIEWER at a running viewer, or set "
            "ConnectOptions::spawnViewer)";
        return e;
    }
    auto binary = resolveViewerBinary(o);
    if (!binary)
        return binary.error();
    if (auto spawned = spawnViewer(binary.value(), _endpoint, o.viewerArguments); !spawned) {
        return spawned.error();
    }
    ok = waitForConnection(o.spawnTimeout);
    if (ok)
        return std::nullopt;
    Error e = ok.error();
    if (e.code == ErrorCode::Timeout) {
        e.message = "started " + binary.value() + " --listen " + _endpoint +
                    " but it did not answer within " + millis(o.spawnTimeout);
    }
    return e;
}

}  // namespace nb::detail
