// nb::Session: one client's connection to a Nubuck viewer.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "nb/animation.h"
#include "nb/camera.h"
#include "nb/connect_options.h"
#include "nb/error.h"
#include "nb/events.h"
#include "nb/graph.h"
#include "nb/ids.h"
#include "nb/log_level.h"
#include "nb/log_stream.h"
#include "nb/mesh_properties.h"
#include "nb/operator_spec.h"
#include "nb/panel.h"
#include "nb/recording.h"
#include "nb/result.h"
#include "nb/selection.h"
#include "nb/snapshot.h"
#include "nb/text_properties.h"

#if defined(__GNUC__)
#define NB_PRINTF_FORMAT(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define NB_PRINTF_FORMAT(fmt, args)
#endif

namespace nb {

namespace detail {
class SessionCore;
}

enum class ConnectionState : std::uint8_t {
    Connecting,  ///< no viewer yet (or lost it); state is kept and sent on connect
    Connected,   ///< handshake done
    Refused,     ///< the viewer refused this client; nothing more is sent
    Closed,      ///< `close()` was called
};

/// Counters of what the session put on the wire (for tests and benchmarks).
struct SessionStats {
    std::uint64_t framesSent = 0;
    std::uint64_t bytesSent = 0;
    std::uint64_t framesReceived = 0;
    std::uint64_t connects = 0;  ///< completed handshakes, including reconnects
};

/// What one `updateMesh` put on the wire.
struct UpdateStats {
    std::size_t frames = 0;
    std::size_t bytes = 0;  ///< frame bodies, without the session/seq header
};

/// A client's connection to one viewer. The session owns a background I/O thread with the
/// ZeroMQ DEALER socket: it handshakes, sends heartbeats, notices when the viewer goes
/// away (heartbeat timeout, disconnect, "no handshake" errors), reconnects, and then
/// re-sends everything this session created (entities, properties, graphs, operators,
/// panels, vertex editors), so a restarted viewer shows the same world.
///
/// Calls that change the world return at once: they validate, encode and queue. Bad
/// arguments are caught before anything is sent: the `try...` calls return the error,
/// the others pass it to the error handler (`ConnectOptions::errorHandler`). Messages
/// keep their order. Viewer events are queued and delivered to your handlers only inside
/// `processEvents` (and the waiting calls: `step`, `waitForAnimations`, queries), on the
/// calling thread, so handlers need no locking.
///
/// The waiting calls never outlive the viewer: they fail with `ErrorCode::ViewerError`
/// as soon as the viewer rejects the request, and with `ErrorCode::NotConnected` when the
/// connection the request went out on is lost (the viewer closed, or was silent for the
/// heartbeat timeout). A request made while no viewer is connected is sent after the
/// next handshake and waits for its timeout.
///
/// Thread-safety: use a session from one thread at a time (it is not synchronized, like
/// a std::vector); moving it to another thread between calls is fine. Handlers run on
/// the thread that calls `processEvents`. Ids, graphs and specs are plain values.
///
/// Shutdown: the destructor (or `close()`) sends Goodbye if connected, stops the I/O
/// thread and closes the socket with linger 0: it returns within a few milliseconds
/// even when the viewer is dead, and unsent messages are dropped. Entities stay in the
/// viewer, marked as owned by a disconnected client.
class Session {
public:
    /// A closed session; assign a connected one to use it.
    Session();
    ~Session();
    Session(Session&& other) noexcept;
    Session& operator=(Session&& other) noexcept;
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    /// Connects (and, with `spawnViewer`, starts a viewer). Returns the error when the
    /// viewer refuses, no viewer answers within the timeout (with `waitForViewer`), or a
    /// spawn fails.
    static Result<Session> tryConnect(ConnectOptions options = {});
    /// Like `tryConnect`, but reports a failure to the error handler and returns a
    /// session that keeps trying in the background (unless refused).
    static Session connect(ConnectOptions options = {});

    ConnectionState state() const;
    bool isConnected() const { return state() == ConnectionState::Connected; }
    /// The endpoint this session connects to.
    const std::string& endpoint() const;
    /// This process's random client instance (non-zero).
    ClientInstance clientInstance() const;
    /// The viewer's session number (0 until connected).
    std::uint32_t sessionNumber() const;
    SessionStats stats() const;
    /// Replaces the error handler (see `ConnectOptions::errorHandler`).
    void setErrorHandler(std::function<void(const Error&)> handler);
    /// Sends Goodbye and stops; later calls fail with `ErrorCode::Closed`.
    void close();

    // --- entities -------------------------------------------------------------------
    MeshId createMesh(const MeshProperties& properties = {});
    Result<MeshId> tryCreateMesh(const MeshProperties& properties = {});
    /// Creates a mesh and sends its graph.
    MeshId createMesh(const Graph& graph, const MeshProperties& properties = {});
    TextId createText(const TextProperties& properties);
    Result<TextId> tryCreateText(const TextProperties& properties);
    void destroy(MeshId mesh);
    void destroy(TextId text);
    Result<void> tryDestroy(MeshId mesh);
    Result<void> tryDestroy(TextId text);

    void setMeshProperties(MeshId mesh, const MeshProperties& properties);
    Result<void> trySetMeshProperties(MeshId mesh, const MeshProperties& properties);
    void setName(MeshId mesh, std::string name);
    void setRenderMode(MeshId mesh, RenderMode mode);
    void setShading(MeshId mesh, ShadingMode shading);
    void setTransparency(MeshId mesh, TransparencyMode mode, float opacity);
    void setElementStyle(MeshId mesh, ElementStyle style);
    void setHiddenLines(MeshId mesh, bool hiddenLines);
    void setVisible(MeshId mesh, bool visible);
    void setWorldPosition(MeshId mesh, const Vec3& position);
    void setWorldScale(MeshId mesh, const Vec3& scale);
    void setTextProperties(TextId text, const TextProperties& properties);
    Result<void> trySetTextProperties(TextId text, const TextProperties& properties);
    /// Bakes world position and scale into the vertex positions (in the viewer and in
    /// what this session re-sends); your `Graph` keeps its local positions, so apply
    /// the same transformation there before the next `updateMesh`.
    void applyTransformation(MeshId mesh);
    Result<void> tryApplyTransformation(MeshId mesh);

    /// Sends what changed in `graph` since this mesh last got an update: nothing if
    /// nothing changed, a few bytes for a moved vertex. Costs O(changes) when `graph`
    /// is the object last sent to this mesh; a different graph object (e.g. a fresh
    /// adapter result) is compared with what was sent, element by element, and still
    /// sends only the differences. Marks `graph`'s changes as sent.
    void updateMesh(MeshId mesh, const Graph& graph);
    Result<UpdateStats> tryUpdateMesh(MeshId mesh, const Graph& graph);

    // --- log ------------------------------------------------------------------------
    /// Shows `text` verbatim in the viewer's log.
    void log(std::string_view text, LogLevel level = LogLevel::Info);
    Result<void> tryLog(std::string_view text, LogLevel level = LogLevel::Info);
    /// printf-style; the formatted text is sent verbatim (so "%" in arguments is safe).
    void logf(const char* format, ...) NB_PRINTF_FORMAT(2, 3);
    void logf(LogLevel level, const char* format, ...) NB_PRINTF_FORMAT(3, 4);
    /// Stream-style: `session.logStream() << "n = " << n;` sends when the statement ends.
    LogStream logStream(LogLevel level = LogLevel::Info);

    // --- operators and panels -------------------------------------------------------
    OperatorId registerOperator(const OperatorSpec& spec);
    Result<OperatorId> tryRegisterOperator(const OperatorSpec& spec);
    void unregisterOperator(OperatorId op);
    /// Tells the viewer the operator is done (reply to an invoke or a finish request).
    void finishOperator(OperatorId op);
    /// Declines an invocation; the viewer keeps the previous operator.
    void declineOperator(OperatorId op, std::string reason);
    /// Defines (or replaces) the panel shown while `op` is active.
    void definePanel(OperatorId op, const Panel& panel);
    Result<void> tryDefinePanel(OperatorId op, const Panel& panel);
    void updateWidget(OperatorId op, WidgetId widget, const WidgetUpdate& update);
    Result<void> tryUpdateWidget(OperatorId op, WidgetId widget, const WidgetUpdate& update);
    /// Lets the user select and drag the mesh's vertices; `axisFlags` bit 0 x, 1 y, 2 z
    /// (0 = all axes). Edits arrive as `VertexEditedEvent`s.
    void enableVertexEditor(MeshId mesh, bool enabled = true, std::uint32_t axisFlags = 0);

    // --- events ---------------------------------------------------------------------
    /// Handlers run inside `processEvents` (and the waiting calls), in registration order.
    HandlerId onOperatorInvoked(std::function<void(const OperatorInvokedEvent&)> handler);
    HandlerId onOperatorFinishRequest(
        std::function<void(const OperatorFinishRequestEvent&)> handler);
    HandlerId onWidget(std::function<void(const WidgetEvent&)> handler);
    /// Only events of this widget of this operator.
    HandlerId onWidget(OperatorId op, WidgetId widget,
                       std::function<void(const WidgetEvent&)> handler);
    HandlerId onMouse(std::function<void(const MouseEvent&)> handler);
    HandlerId onKey(std::function<void(const KeyEvent&)> handler);
    HandlerId onSelectionChanged(std::function<void(const SelectionChangedEvent&)> handler);
    HandlerId onVertexEdited(std::function<void(const VertexEditedEvent&)> handler);
    HandlerId onAnimationsDone(std::function<void(const AnimationsDoneEvent&)> handler);
    HandlerId onStepPermission(std::function<void(const StepPermissionEvent&)> handler);
    void removeHandler(HandlerId handler);

    /// Delivers queued events (and viewer errors) to handlers; waits up to `timeout` for
    /// the first one. Returns the number delivered.
    std::size_t processEvents(std::chrono::milliseconds timeout = std::chrono::milliseconds{0});

    // --- animations and stepping ----------------------------------------------------
    AnimationId animate(const Animation& animation);
    Result<AnimationId> tryAnimate(const Animation& animation);
    void stopAnimation(AnimationId animation);
    /// Blocks until the named animations (all of this session's when empty) have ended,
    /// delivering other events meanwhile. Times out after `timeout` (default: the
    /// request timeout).
    Result<void> tryWaitForAnimations(std::span<const AnimationId> animations = {},
                                      std::chrono::milliseconds timeout = std::chrono::milliseconds{
                                          0});
    /// Sends a checkpoint without waiting.
    CheckpointId checkpoint(const StepCheckpoint& checkpoint);
    /// Sends a checkpoint and blocks until the viewer permits the next step, delivering
    /// other events meanwhile. A zero timeout waits as long as the viewer is there (the
    /// user may be thinking). Returns the user's answer: `Step`; `NextPhase`, after which
    /// the viewer answers `Step` to the following checkpoints of the same phase; `Run`,
    /// after which it answers `Run` to every later one; or `Abort`. A viewer without step
    /// buttons answers `Run`.
    Result<StepMode> tryStep(const StepCheckpoint& checkpoint,
                             std::chrono::milliseconds timeout = std::chrono::milliseconds{0});

    // --- queries and camera ---------------------------------------------------------
    /// Each waits up to the request timeout, delivering events meanwhile.
    Result<Selection> trySelection();
    Result<Snapshot> trySnapshot();
    /// Only the named entities (e.g. a selection's), each with its owner (0: this
    /// session); entities that do not exist are left out, an empty list gives an empty
    /// snapshot.
    Result<Snapshot> trySnapshot(std::span<const EntityRef> entities);
    Result<WorldHash> tryWorldHash();
    /// Returns once the viewer has applied every message sent before.
    Result<void> trySync();
    Result<Screenshot> tryScreenshot(const ScreenshotRequest& request = {});

    // --- recordings (nb/recording.h) -------------------------------------------------
    /// Sends a recording's messages to the viewer as this session's own, at the recorded
    /// pace times `options.speed`, waiting again at the checkpoints that waited; then
    /// syncs. Connect under `recordingClientName(path)` for the original world hash. An
    /// unreadable or corrupt file fails before or where it breaks (what came before stays
    /// sent).
    Result<ReplayStats> tryReplay(const std::string& path, const ReplayOptions& options = {});
    Result<Camera> tryCamera();
    void setCamera(const Camera& camera);
    void frameScene();

private:
    friend class LogStream;
    explicit Session(std::unique_ptr<detail::SessionCore> core);
    std::unique_ptr<detail::SessionCore> _core;
};

}  // namespace nb
