/// \file
/// nb::Session: one client's connection to a Nubuck viewer.
/// \ingroup session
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
#include "nb/video.h"

namespace nb {

/// \addtogroup session
/// @{

namespace detail {
class SessionCore;
}

/// Where a session's connection stands (Session::state).
enum class ConnectionState : std::uint8_t {
    Connecting,  ///< no viewer yet (or lost it); state is kept and sent on connect
    Connected,   ///< handshake done
    Refused,     ///< the viewer refused this client; nothing more is sent
    Closed,      ///< `close()` was called
};

/// Counters of what the session put on the wire (for tests and benchmarks).
struct SessionStats {
    /// Frames put on the wire.
    std::uint64_t framesSent = 0;
    /// Bytes of those frames.
    std::uint64_t bytesSent = 0;
    /// Frames received from the viewer.
    std::uint64_t framesReceived = 0;
    std::uint64_t connects = 0;  ///< completed handshakes, including reconnects
};

/// What one `updateMesh` put on the wire.
struct UpdateStats {
    /// Frames sent for the update (0 when nothing changed).
    std::size_t frames = 0;
    std::size_t bytes = 0;  ///< frame bodies, without the session/seq header
};

/// A client's connection to one viewer. The session owns a background I/O thread with the
/// ZeroMQ DEALER socket: it handshakes, sends heartbeats, notices when the viewer goes
/// away (heartbeat timeout, disconnect, "no handshake" errors), reconnects, and then
/// re-sends everything this session created (entities, properties, graphs, operators,
/// panels, vertex editors), so a restarted viewer shows the same world.
///
/// Calls that change the world return at once: they validate, encode and queue; bad
/// arguments are caught before anything is sent. Messages keep their order. Viewer events
/// are queued and delivered to your handlers only inside `processEvents` (and the waiting
/// calls: `step`, `waitForAnimations`, the queries), on the calling thread, so handlers
/// need no locking.
///
/// Errors, one policy for the whole API: every call that can fail comes as a pair.
/// `tryX(...)` returns `nb::Result<T>` (truthy on success) and reports nothing. The plain
/// `x(...)` is `tryX` whose failure goes to an error handler; it then returns a
/// value-initialised `T` (an invalid id, an empty selection, snapshot or camera,
/// `StepMode::Step`, nothing). A session's handler is `ConnectOptions::errorHandler` (or
/// `setErrorHandler`); it also gets the errors the viewer reports later, inside
/// `processEvents`. Without one the error is printed to stderr and the program goes on
/// (a viewer may come back); `nb::throwError` as the handler makes the plain calls throw
/// `nb::Exception` instead. Value types without a session (`nb::Graph`,
/// `nb::recordingClientName`) have `nb::throwError` as their fixed handler: their plain
/// calls throw.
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
    /// Takes over `other`'s connection; `other` is then closed.
    Session(Session&& other) noexcept;
    /// Closes this session, then takes over `other`'s connection.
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

    /// Where the connection stands now.
    ConnectionState state() const;
    /// True while a viewer is connected (handshake done).
    bool isConnected() const { return state() == ConnectionState::Connected; }
    /// The endpoint this session connects to.
    const std::string& endpoint() const;
    /// This process's random client instance (non-zero).
    ClientInstance clientInstance() const;
    /// The viewer's session number (0 until connected).
    std::uint32_t sessionNumber() const;
    /// What the session has put on the wire so far.
    SessionStats stats() const;
    /// Replaces the error handler (see `ConnectOptions::errorHandler`).
    void setErrorHandler(std::function<void(const Error&)> handler);
    /// Sends Goodbye and stops; later calls fail with `ErrorCode::Closed`.
    void close();

    /// \name Entities
    /// @{

    /// Creates an empty mesh with these properties; send its graph with updateMesh.
    MeshId createMesh(const MeshProperties& properties = {});
    /// Like createMesh, returning the error.
    Result<MeshId> tryCreateMesh(const MeshProperties& properties = {});
    /// Creates a mesh and sends its graph (see updateMesh: it marks `graph`'s changes as
    /// sent).
    MeshId createMesh(Graph& graph, const MeshProperties& properties = {});
    /// Like createMesh, for a graph that is not kept (e.g. an adapter's result).
    MeshId createMesh(Graph&& graph, const MeshProperties& properties = {});
    /// Like createMesh, returning the error.
    Result<MeshId> tryCreateMesh(Graph& graph, const MeshProperties& properties = {});
    /// Like createMesh, returning the error.
    Result<MeshId> tryCreateMesh(Graph&& graph, const MeshProperties& properties = {});
    /// Creates a text label; expects `properties.text` set.
    TextId createText(const TextProperties& properties);
    /// Like createText, returning the error.
    Result<TextId> tryCreateText(const TextProperties& properties);
    /// Removes the mesh from the viewer's world.
    void destroy(MeshId mesh);
    /// Removes the text label from the viewer's world.
    void destroy(TextId text);
    /// Like destroy, returning the error (e.g. an unknown id).
    Result<void> tryDestroy(MeshId mesh);
    /// Like destroy, returning the error (e.g. an unknown id).
    Result<void> tryDestroy(TextId text);

    /// Changes the properties that `properties` sets (see MeshProperties).
    void setMeshProperties(MeshId mesh, const MeshProperties& properties);
    /// Like setMeshProperties, returning the error.
    Result<void> trySetMeshProperties(MeshId mesh, const MeshProperties& properties);
    /// Renames the mesh (outliner, snapshots).
    void setName(MeshId mesh, std::string name);
    /// Like setName, returning the error.
    Result<void> trySetName(MeshId mesh, std::string name);
    /// Chooses which elements the mesh draws.
    void setRenderMode(MeshId mesh, RenderMode mode);
    /// Like setRenderMode, returning the error.
    Result<void> trySetRenderMode(MeshId mesh, RenderMode mode);
    /// Chooses how the mesh's faces are lit.
    void setShading(MeshId mesh, ShadingMode shading);
    /// Like setShading, returning the error.
    Result<void> trySetShading(MeshId mesh, ShadingMode shading);
    /// Sets how transparent faces are ordered and their opacity in [0, 1].
    void setTransparency(MeshId mesh, TransparencyMode mode, float opacity);
    /// Like setTransparency, returning the error.
    Result<void> trySetTransparency(MeshId mesh, TransparencyMode mode, float opacity);
    /// Chooses how the mesh draws vertices and edges.
    void setElementStyle(MeshId mesh, ElementStyle style);
    /// Like setElementStyle, returning the error.
    Result<void> trySetElementStyle(MeshId mesh, ElementStyle style);
    /// Draws the edges behind the faces dashed, or not.
    void setHiddenLines(MeshId mesh, bool hiddenLines);
    /// Like setHiddenLines, returning the error.
    Result<void> trySetHiddenLines(MeshId mesh, bool hiddenLines);
    /// Shows or hides the mesh.
    void setVisible(MeshId mesh, bool visible);
    /// Like setVisible, returning the error.
    Result<void> trySetVisible(MeshId mesh, bool visible);
    /// Places the mesh: world position = local position * scale + `position`.
    void setWorldPosition(MeshId mesh, const Vec3& position);
    /// Like setWorldPosition, returning the error.
    Result<void> trySetWorldPosition(MeshId mesh, const Vec3& position);
    /// Scales the mesh; every component > 0.
    void setWorldScale(MeshId mesh, const Vec3& scale);
    /// Like setWorldScale, returning the error.
    Result<void> trySetWorldScale(MeshId mesh, const Vec3& scale);
    /// Changes the properties that `properties` sets.
    void setTextProperties(TextId text, const TextProperties& properties);
    /// Like setTextProperties, returning the error.
    Result<void> trySetTextProperties(TextId text, const TextProperties& properties);
    /// Bakes world position and scale into the vertex positions (in the viewer and in
    /// what this session re-sends); your `Graph` keeps its local positions, so apply
    /// the same transformation there before the next `updateMesh`.
    void applyTransformation(MeshId mesh);
    /// Like applyTransformation, returning the error.
    Result<void> tryApplyTransformation(MeshId mesh);

    /// Sends what changed in `graph` since this mesh last got an update: nothing if
    /// nothing changed, a few bytes for a moved vertex. Costs O(changes) when `graph`
    /// is the object last sent to this mesh; a different graph object (e.g. a fresh
    /// adapter result) is compared with what was sent, element by element, and still
    /// sends only the differences. Marks `graph`'s changes as sent: it consumes the
    /// graph's change journal, hence the non-const reference.
    void updateMesh(MeshId mesh, Graph& graph);
    /// Like updateMesh, for a graph that is not kept (e.g. an adapter's result): compared
    /// with what was sent.
    void updateMesh(MeshId mesh, Graph&& graph);
    /// Like updateMesh, returning the error or what went on the wire.
    Result<UpdateStats> tryUpdateMesh(MeshId mesh, Graph& graph);
    /// Like updateMesh, returning the error or what went on the wire.
    Result<UpdateStats> tryUpdateMesh(MeshId mesh, Graph&& graph);

    /// @}

    /// \name Log
    /// @{

    /// Shows `text` verbatim in the viewer's log.
    void log(std::string_view text, LogLevel level = LogLevel::Info);
    /// Like log, returning the error.
    Result<void> tryLog(std::string_view text, LogLevel level = LogLevel::Info);
    /// printf-style; the formatted text is sent verbatim (so "%" in arguments is safe).
    /// GCC and Clang check the format against the arguments (other compilers ignore the
    /// `gnu::` attribute); no macro is defined for it.
    [[gnu::format(printf, 2, 3)]] void logf(const char* format, ...);
    /// printf-style, at `level`.
    [[gnu::format(printf, 3, 4)]] void logf(LogLevel level, const char* format, ...);
    /// Stream-style: `session.logStream() << "n = " << n;` sends when the statement ends.
    LogStream logStream(LogLevel level = LogLevel::Info);

    /// @}

    /// \name Operators and panels
    /// @{

    /// Adds a menu entry (OperatorSpec); its invocations arrive as OperatorInvokedEvent.
    OperatorId registerOperator(const OperatorSpec& spec);
    /// Like registerOperator, returning the error.
    Result<OperatorId> tryRegisterOperator(const OperatorSpec& spec);
    /// Removes the operator's menu entry and panel.
    void unregisterOperator(OperatorId op);
    /// Like unregisterOperator, returning the error.
    Result<void> tryUnregisterOperator(OperatorId op);
    /// Tells the viewer the operator is done (reply to an invoke or a finish request).
    void finishOperator(OperatorId op);
    /// Like finishOperator, returning the error.
    Result<void> tryFinishOperator(OperatorId op);
    /// Declines an invocation; the viewer keeps the previous operator.
    void declineOperator(OperatorId op, std::string reason);
    /// Like declineOperator, returning the error.
    Result<void> tryDeclineOperator(OperatorId op, std::string reason);
    /// Defines (or replaces) the panel shown while `op` is active.
    void definePanel(OperatorId op, const Panel& panel);
    /// Like definePanel, returning the error (e.g. Panel::validate's).
    Result<void> tryDefinePanel(OperatorId op, const Panel& panel);
    /// Changes a widget of the operator's panel: its value, enabled state, range or items.
    void updateWidget(OperatorId op, WidgetId widget, const WidgetUpdate& update);
    /// Like updateWidget, returning the error.
    Result<void> tryUpdateWidget(OperatorId op, WidgetId widget, const WidgetUpdate& update);
    /// Lets the user select and drag the mesh's vertices; `axisFlags` bit 0 x, 1 y, 2 z
    /// (0 = all axes). Edits arrive as `VertexEditedEvent`s. With `VertexEditorScope::EditMode`
    /// the editor acts only in the viewer's edit mode on the selected mesh (object-mode
    /// clicks still select the mesh), the way the built-in operators' meshes are edited.
    void enableVertexEditor(MeshId mesh, bool enabled = true, std::uint32_t axisFlags = 0,
                            VertexEditorScope scope = VertexEditorScope::Always);
    /// Like enableVertexEditor, returning the error.
    Result<void> tryEnableVertexEditor(MeshId mesh, bool enabled = true,
                                       std::uint32_t axisFlags = 0,
                                       VertexEditorScope scope = VertexEditorScope::Always);

    /// @}

    /// \name Events
    /// Handlers run inside `processEvents` (and the waiting calls), in registration order,
    /// on the thread that calls them; each `on...` call returns an id for removeHandler.
    /// @{

    /// The user invoked one of this session's operators.
    HandlerId onOperatorInvoked(std::function<void(const OperatorInvokedEvent&)> handler);
    /// The user popped the operator or invoked another: finish with finishOperator.
    HandlerId onOperatorFinishRequest(
        std::function<void(const OperatorFinishRequestEvent&)> handler);
    /// Every widget event of this session's panels.
    HandlerId onWidget(std::function<void(const WidgetEvent&)> handler);
    /// Only events of this widget of this operator.
    HandlerId onWidget(OperatorId op, WidgetId widget,
                       std::function<void(const WidgetEvent&)> handler);
    /// Mouse events over the render view while this client's operator is active.
    HandlerId onMouse(std::function<void(const MouseEvent&)> handler);
    /// Key events over the render view while this client's operator is active.
    HandlerId onKey(std::function<void(const KeyEvent&)> handler);
    /// Every change of the viewer's selection.
    HandlerId onSelectionChanged(std::function<void(const SelectionChangedEvent&)> handler);
    /// Selections and drags of vertices in meshes with a vertex editor.
    HandlerId onVertexEdited(std::function<void(const VertexEditedEvent&)> handler);
    /// Animation barriers reached.
    HandlerId onAnimationsDone(std::function<void(const AnimationsDoneEvent&)> handler);
    /// The viewer's answers to checkpoints sent with checkpoint().
    HandlerId onStepPermission(std::function<void(const StepPermissionEvent&)> handler);
    /// Removes a handler; it is not called again.
    void removeHandler(HandlerId handler);

    /// Delivers queued events (and viewer errors) to handlers; waits up to `timeout` for
    /// the first one. Returns the number delivered.
    std::size_t processEvents(std::chrono::milliseconds timeout = std::chrono::milliseconds{0});

    /// @}

    /// \name Animations and stepping
    /// @{

    /// Starts the animation in the viewer; returns at once.
    AnimationId animate(const Animation& animation);
    /// Like animate, returning the error (e.g. unknown elements, mismatched targets).
    Result<AnimationId> tryAnimate(const Animation& animation);
    /// Stops the animation where it is.
    void stopAnimation(AnimationId animation);
    /// Like stopAnimation, returning the error.
    Result<void> tryStopAnimation(AnimationId animation);
    /// Blocks until the named animations (all of this session's when empty) have ended,
    /// delivering other events meanwhile. Times out after `timeout` (default: the
    /// request timeout).
    void waitForAnimations(std::span<const AnimationId> animations = {},
                           std::chrono::milliseconds timeout = std::chrono::milliseconds{0});
    /// Like waitForAnimations, returning the error.
    Result<void> tryWaitForAnimations(std::span<const AnimationId> animations = {},
                                      std::chrono::milliseconds timeout = std::chrono::milliseconds{
                                          0});
    /// Sends a checkpoint without waiting.
    CheckpointId checkpoint(const StepCheckpoint& checkpoint);
    /// Like checkpoint, returning the error.
    Result<CheckpointId> tryCheckpoint(const StepCheckpoint& checkpoint);
    /// Sends a checkpoint and blocks until the viewer permits the next step, delivering
    /// other events meanwhile. A zero timeout waits as long as the viewer is there (the
    /// user may be thinking). Returns the user's answer: `Step`; `NextPhase`, after which
    /// the viewer answers `Step` to the following checkpoints of the same phase; `Run`,
    /// after which it answers `Run` to every later one; or `Abort`. A viewer without step
    /// buttons answers `Run`. After a failure (reported to the error handler) it returns
    /// `StepMode::Step`.
    StepMode step(const StepCheckpoint& checkpoint,
                  std::chrono::milliseconds timeout = std::chrono::milliseconds{0});
    /// Like step, returning the error.
    Result<StepMode> tryStep(const StepCheckpoint& checkpoint,
                             std::chrono::milliseconds timeout = std::chrono::milliseconds{0});

    /// @}

    /// \name Queries and camera
    /// @{

    /// The user's selection. Like every query, it waits up to the request timeout
    /// (ConnectOptions::requestTimeout), delivering events meanwhile.
    Selection selection();
    /// Like selection, returning the error.
    Result<Selection> trySelection();
    /// The whole world: every client's meshes and texts with their graphs and properties.
    Snapshot snapshot();
    /// Like snapshot, returning the error.
    Result<Snapshot> trySnapshot();
    /// Only the named entities (e.g. a selection's), each with its owner (0: this
    /// session); entities that do not exist are left out, an empty list gives an empty
    /// snapshot.
    Snapshot snapshot(std::span<const EntityRef> entities);
    /// Like snapshot, returning the error.
    Result<Snapshot> trySnapshot(std::span<const EntityRef> entities);
    /// The canonical world hash (equal worlds have equal hashes, whichever client made them).
    WorldHash worldHash();
    /// Like worldHash, returning the error.
    Result<WorldHash> tryWorldHash();
    /// Returns once the viewer has applied every message sent before.
    void sync();
    /// Like sync, returning the error.
    Result<void> trySync();
    /// Renders the view to PNG or SVG (see ScreenshotRequest); headless viewers render too.
    Screenshot screenshot(const ScreenshotRequest& request = {});
    /// Like screenshot, returning the error.
    Result<Screenshot> tryScreenshot(const ScreenshotRequest& request = {});
    /// Asks the viewer for a video of steps of its timeline (see VideoRequest), e.g. of
    /// this run at its end; changes not yet in a step become one first. Returns once the
    /// file is written (rendering may take a while; the wait is the request timeout,
    /// ConnectOptions::requestTimeout, on top of the viewer's work), or the viewer's
    /// error: an unknown container, an odd size, an unwritable path, an empty range, a
    /// viewer without a renderer, or the user's Cancel in the window's progress dialog.
    /// Arguments are checked before any frame is rendered, and a failed video leaves no
    /// file behind.
    Result<Video> trySaveVideo(const VideoRequest& request);
    /// The plain form of trySaveVideo: an empty Video after a failure.
    Video saveVideo(const VideoRequest& request);
    /// The viewer's camera.
    Camera camera();
    /// Like camera, returning the error.
    Result<Camera> tryCamera();
    /// Moves the viewer's camera; expects finite values.
    void setCamera(const Camera& camera);
    /// Like setCamera, returning the error.
    Result<void> trySetCamera(const Camera& camera);
    /// Moves the camera so the whole scene is in view (as Home does).
    void frameScene();
    /// Like frameScene, returning the error.
    Result<void> tryFrameScene();

    /// @}

    /// \name Recordings (see nb/recording.h)
    /// @{

    /// Sends a recording's messages to the viewer as this session's own, at the recorded
    /// pace times `options.speed`, waiting again at the checkpoints that waited; then
    /// syncs. Connect under `recordingClientName(path)` for the original world hash. An
    /// unreadable or corrupt file fails before or where it breaks (what came before stays
    /// sent).
    ReplayStats replay(const std::string& path, const ReplayOptions& options = {});
    /// Like replay, returning the error.
    Result<ReplayStats> tryReplay(const std::string& path, const ReplayOptions& options = {});

    /// @}

private:
    friend class LogStream;
    explicit Session(std::unique_ptr<detail::SessionCore> core);
    std::unique_ptr<detail::SessionCore> _core;
};

/// @}

}  // namespace nb
