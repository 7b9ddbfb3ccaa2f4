// detail::SessionCore: the user-thread half of nb::Session.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "io_thread.h"
#include "message_codec.h"
#include "nb/session.h"
#include "recording_file.h"
#include "session_channel.h"
#include "session_state.h"

namespace nb::detail {

/// Owns the state, the queues and the I/O thread of one session; runs on the user's
/// thread. nb::Session's calls validate and encode, then hand frames to `pushStateful`
/// / `pushVolatile`; waits (`processEvents`, queries, steps) take notices from the I/O
/// thread and dispatch events to the handlers.
class SessionCore {
public:
    explicit SessionCore(ConnectOptions options);
    ~SessionCore();

    /// Starts a session per `options` (waiting, spawning a viewer) and returns it with
    /// the error that kept it from connecting, if any.
    static std::pair<std::unique_ptr<SessionCore>, std::optional<Error>> connect(
        ConnectOptions options);

    const ConnectOptions& options() const { return _options; }
    const std::string& endpoint() const { return _endpoint; }
    ClientInstance instance() const { return _instance; }
    SessionChannel& channel() { return _channel; }
    SessionState& state() { return _state; }
    bool closed() const { return _closed; }
    void setErrorHandler(std::function<void(const Error&)> handler);

    /// Passes an error to the handler (stderr by default).
    void report(const Error& error);
    /// report() on `core`, or stderr when there is none (a default-constructed session).
    static void reportTo(SessionCore* core, const Error& error);
    static Error closedError();

    /// Expects `body` to fit; call checkSize first.
    void pushStateful(std::uint64_t version, std::string body);
    /// Records a change of the state that is re-sent after a reconnect, and queues its
    /// message: `record(state)` runs under the state's lock and returns an error to refuse
    /// the change (nothing is queued then); the message goes out stamped with the state's
    /// new version. Expects `body` to fit (checkSize).
    template <class Record>
    Result<void> commitStateful(std::string body, Record&& record) {
        std::uint64_t version;
        {
            std::lock_guard lock(_state.mutex);
            if (Result<void> ok = record(_state); !ok)
                return ok;
            version = ++_state.version;
        }
        pushStateful(version, std::move(body));
        return {};
    }
    void pushVolatile(std::string body);
    /// An error when `bodyBytes` plus the frame header exceeds the frame limit.
    Result<void> checkSize(std::size_t bodyBytes, const char* what) const;

    std::uint32_t nextId(std::uint32_t& counter) { return counter++; }
    std::uint32_t nextMesh = 1, nextText = 1, nextOperator = 1, nextAnimation = 1, nextBarrier = 1,
                  nextCheckpoint = 1, nextQuery = 1, nextRequest = 1;

    // Handlers.
    using AnyHandler =
        std::variant<std::function<void(const OperatorInvokedEvent&)>,
                     std::function<void(const OperatorFinishRequestEvent&)>,
                     std::function<void(const WidgetEvent&)>,
                     std::function<void(const MouseEvent&)>, std::function<void(const KeyEvent&)>,
                     std::function<void(const SelectionChangedEvent&)>,
                     std::function<void(const VertexEditedEvent&)>,
                     std::function<void(const AnimationsDoneEvent&)>,
                     std::function<void(const StepPermissionEvent&)>>;
    HandlerId addHandler(AnyHandler handler,
                         std::optional<std::pair<OperatorId, WidgetId>> widget = {});
    void removeHandler(HandlerId id);

    std::size_t processEvents(std::chrono::milliseconds timeout);

    /// Sends `body` as a request the viewer answers and waits for the first notice
    /// `match` accepts, dispatching the others. Fails with the viewer's error when it
    /// rejects the frame, with NotConnected when the connection the request went out on
    /// is lost (a request queued while no viewer is connected waits for one), with
    /// Refused, or with Timeout after `timeout` (none: no limit). `what` names the
    /// awaited answer in the timeout message ("no <what> within 200 ms").
    using Matcher = std::function<bool(Notice&)>;
    Result<Notice> request(std::string body, const Matcher& match,
                           std::optional<std::chrono::milliseconds> timeout, const char* what);

    /// Sends a query and waits for its reply (a video's up to kVideoPatience).
    Result<QueryReplyMessage> query(QueryKind kind, const ScreenshotRequest& screenshot = {},
                                    std::span<const EntityRef> entities = {},
                                    const VideoRequest& video = {});
    /// How long a video query may keep the viewer silent and the user waiting.
    static constexpr std::chrono::milliseconds kVideoPatience{std::chrono::hours(1)};

    void close();

private:
    Result<void> waitForConnection(std::chrono::milliseconds timeout);
    // connect()'s work: waits for (or starts) the viewer; the reason when it gave up.
    std::optional<Error> connectOnce();
    void push(OutgoingFrame frame);
    std::size_t dispatch(Notice& notice);

    ConnectOptions _options;
    std::string _endpoint;
    ClientInstance _instance = 0;
    std::function<void(const Error&)> _errorHandler;
    SessionChannel _channel;
    SessionState _state;
    std::unique_ptr<IoThread> _io;
    std::unique_ptr<RecordingWriter> _recorder;  // set when the session records
    bool _closed = false;
    // Why connect() gave up: requests fail with it at once while no viewer is connected
    // (instead of waiting out their own timeout).
    std::optional<Error> _connectFailure;

    struct HandlerEntry {
        HandlerId id;
        AnyHandler handler;
        std::optional<std::pair<OperatorId, WidgetId>> widget;
    };
    std::vector<HandlerEntry> _handlers;
    std::uint32_t _nextHandler = 1;
};

/// The plain form of a `try...` call, the one error policy of nb::Session: a failure goes
/// to the session's error handler and the call returns a value-initialised `T`.
template <class T>
T plainResult(SessionCore* core, Result<T> result) {
    if (result.ok())
        return std::move(result).value();
    SessionCore::reportTo(core, result.error());
    return T{};
}

/// plainResult for calls that return nothing.
inline void plainResult(SessionCore* core, const Result<void>& result) {
    if (!result.ok())
        SessionCore::reportTo(core, result.error());
}

}  // namespace nb::detail
