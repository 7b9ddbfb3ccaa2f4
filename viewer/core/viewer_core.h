#pragma once
// The viewer's core: the ROUTER socket clients connect to, their sessions (handshake,
// heartbeats, timeouts), the world and the models (log, operators, panels, animations,
// checkpoints, vertex editors). Every frame is decoded and validated by the net layer
// before it touches the world; a bad frame gets an Error reply naming its sequence number
// and field, is logged, and changes nothing.
//
// Event-loop agnostic and single-threaded: the owner polls pollFd() (ZMQ_FD, readable
// means "check"; it is edge-triggered, so processIncoming() always drains until the
// socket has nothing left) and calls tick() periodically (every 100 ms or so; heartbeats,
// timeouts, animations). All methods must be called on one thread.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "viewer/core/history.h"
#include "viewer/core/lecture_publisher.h"
#include "viewer/core/lecture_student.h"
#include "viewer/core/viewer_host.h"
#include "viewer/world/animation_spec.h"
#include "viewer/world/log_model.h"
#include "viewer/world/operator_registry.h"
#include "viewer/world/panel_spec.h"
#include "viewer/world/viewer_event.h"
#include "viewer/world/world.h"

namespace nb::viewer {

struct ViewerCoreOptions {
    std::string endpoint = "tcp://127.0.0.1:47800";
    std::string viewerName = "nubuck";
    std::uint32_t maxFrameBytes = 64u << 20;
    std::chrono::milliseconds heartbeatInterval{1000};
    std::chrono::milliseconds heartbeatTimeout{3000};
    int maxQueuedFrames = 1000;
    /// Non-empty: only clients whose Hello carries this token are welcome (the rest are
    /// refused with the reason), e.g. a classroom viewer on a shared network.
    std::string accessToken;
    /// Non-empty (a Z85 CURVE secret key): the client endpoint is encrypted, and clients
    /// need the matching public key (a viewer listening beyond loopback).
    std::string curveSecretKey;
    /// The memory the history of steps (the timeline) may hold; 0 keeps none.
    std::size_t historyBytes = std::size_t(1) << 30;
    /// Set: publish this viewer's world, camera and pointer as a lecture.
    std::optional<LectureOptions> lecture;
    /// Set: show a presenter's lecture (a read-only copy: clients may query, not change).
    std::optional<JoinOptions> join;
};

// Why an edit is refused while `position` of the history is shown.
std::string pastRefusal(std::size_t position);

class ViewerCore {
public:
    explicit ViewerCore(ViewerCoreOptions options = {});
    ~ViewerCore();
    ViewerCore(const ViewerCore&) = delete;
    ViewerCore& operator=(const ViewerCore&) = delete;

    // Binds the endpoint. Returns false with a message (e.g. address in use) on failure.
    bool start(std::string* error);
    // Closes the socket (linger 100 ms); clients notice through their heartbeat timeout
    // and reconnect with resync to the next viewer. Idempotent.
    void stop();
    bool running() const;
    // The bound endpoint (resolves tcp port 0 / wildcards), empty before start().
    std::string endpoint() const;

    // ZMQ_FD of the socket, for QSocketNotifier / poll (read readiness). -1 before start().
    int pollFd() const;
    // Receives and handles every frame that is waiting (never blocks).
    void processIncoming();
    // Heartbeats, heartbeat timeouts, animations. Call every ~100 ms (also drains input,
    // as a safety net for the edge-triggered pollFd()).
    void tick(std::chrono::steady_clock::time_point now);

    // --- Sessions inside this process (a recording the viewer plays itself) ---
    // Opens a session whose frames come from deliverLocal() instead of the socket, as a
    // client named `clientName` that said Hello at `now`. It never times out and is sent
    // nothing (events and answers to it reach nobody); Goodbye ends it as any session.
    SessionId openLocalSession(const std::string& clientName,
                               std::chrono::steady_clock::time_point now);
    // Handles one serialized Envelope of a local session at `now` (session and sequence
    // numbers are not needed: the order of the calls is the order of the frames) exactly
    // as a frame from the socket: decoded, validated and applied, or rejected and logged.
    // Animations it starts start at `now`. Times that go back count as the latest time.
    // False when the frame was rejected or the session is not a live local one.
    bool deliverLocal(SessionId session, std::span<const std::uint8_t> envelope,
                      std::chrono::steady_clock::time_point now);
    // Ends at once, targets applied, the animations `session` waits for (WaitForAnimations),
    // as if their time had passed: a recording played at once, whose client went on only
    // after they ended. The waits are answered by the next tick().
    void finishAnimationsWaitedFor(SessionId session);

    // The live world: what clients change.
    World& world();
    const World& world() const;
    // What the view shows: a step of the history while one is shown (read-only), else the
    // live world.
    const World& shownWorld() const;
    // Every applied change, in steps (history.h).
    History& history();
    const History& history() const;
    const LogModel& log() const;
    const OperatorRegistry& operators() const;
    const PanelModel& panels() const;
    const std::vector<AnimationSpec>& animations() const;
    // The checkpoints clients wait at for the user, oldest first (at most one per session).
    const std::vector<StepCheckpointInfo>& pendingCheckpoints() const;
    const std::vector<VertexEditorSpec>& vertexEditors() const;
    std::vector<SessionInfo> sessions() const;

    // The host gets notifications and serves screenshots and the camera. May be nullptr.
    // Not owned; must outlive the core or be reset first.
    void setHost(ViewerHost* host);

    // Appends a viewer-side entry to the log (and tells the host).
    void logMessage(LogLevel level, std::string text);

    // Sends an event to the session it belongs to:
    // OperatorInvoked, OperatorFinishRequest, WidgetEvent -> the operator's session
    //   (OperatorInvoked also makes it the active operator, and an algorithm the running
    //   one: while it runs, invoking another operator fails until the algorithm finishes
    //   or OperatorFinishRequest pops it, which frees the viewer at once);
    // Mouse, Key -> the active operator's session;
    // SelectionChanged -> every connected session (carries the world's selection);
    // VertexEdited -> the session whose vertex editor is enabled on that mesh;
    // AnimationsDone -> the session named in the event;
    // StepPermission -> the session named in the event; expects that its checkpoint is
    //   among pendingCheckpoints(), drops it there, and after NEXT_PHASE or RUN the core
    //   answers that session's later checkpoints itself (STEP while the phase stays the
    //   same; RUN until the session ends).
    // Returns false with a reason when there is no such session or operator.
    bool sendEvent(const ViewerEvent& event, std::string* error = nullptr);

    // --- Lectures (lecture_publisher.h, lecture_student.h) ---
    // The fds of the lecture's sockets to watch besides pollFd(); processIncoming() reads them.
    std::vector<int> lecturePollFds() const;
    // Starts presenting a lecture (also after start(), from the menu or the console).
    // False with a reason when the sockets cannot bind or this viewer is a student.
    bool startLecture(LectureOptions options, std::string* error);
    // The line students join with; empty unless this viewer presents a lecture.
    std::string lectureJoinLine() const;
    // Who may join this viewer's lecture (for browsers); null unless it presents one.
    LectureGuard* lectureGuard();
    // Set while this viewer shows a presenter's lecture.
    std::optional<LectureStatus> joinedLecture() const;
    // Whether the camera follows the presenter's (default true); the host's camera is
    // set to the presenter's at once when turned on.
    void setFollowPresenter(bool follow);
    // The presenter's cursor over its view while this viewer shows a lecture.
    std::optional<PointerState> presenterPointer() const;
    bool followPresenter() const;

    // Frames handled and rejected since start (for tests and the status bar).
    std::uint64_t framesReceived() const;
    std::uint64_t framesRejected() const;

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

}  // namespace nb::viewer
