#include "viewer/core/viewer_core.h"

#include <zmq.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_map>

#include "viewer/core/animator.h"
#include "viewer/core/history.h"
#include "viewer/core/step_gate.h"
#include "viewer/net/frame_decoder.h"
#include "viewer/net/frame_encoder.h"

namespace nb::viewer {

using Clock = std::chrono::steady_clock;

namespace {

// Compares the whole strings whatever they hold, so the time taken does not tell how much
// of a guessed token was right. An empty expected token accepts everyone.
bool sameToken(const std::string& given, const std::string& expected) {
    if (expected.empty()) {
        return true;
    }
    unsigned difference = given.size() == expected.size() ? 0u : 1u;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        difference |= unsigned(static_cast<unsigned char>(expected[i]) ^
                               static_cast<unsigned char>(i < given.size() ? given[i] : 0));
    }
    return difference == 0;
}

std::string describe(const CommandError& e) {
    std::string text = e.field.empty() ? std::string() : e.field + ": ";
    text += e.message;
    text += " (";
    text += errorCodeName(e.code);
    text += ")";
    return text;
}

}  // namespace

std::string pastRefusal(std::size_t position) {
    return "the view shows step " + std::to_string(position) +
           " of the history, which is read-only: go back to live first";
}

// One connection, known by its ROUTER routing id.
struct Peer {
    std::string routingId;
    SessionId session;  // 0 until the handshake
    ClientInstance instance;
    std::string name;
    std::uint64_t lastSeq = 0;
    std::uint64_t sendSeq = 0;
    Clock::time_point lastReceived;
    Clock::time_point lastSent;
    bool warnedNoHandshake = false;
    bool closing = false;  // said Goodbye; removed after the current frame
    bool local = false;    // frames come from deliverLocal(), nothing is sent to it
};

// The world commands of a student viewer's clients: refused, the lecture's copy is the
// presenter's alone.
class ReadOnlyWorld final : public WorldCommands {
public:
    CommandResult createMesh(MeshKey, const MeshPropertiesUpdate&) override { return refuse(); }
    CommandResult createText(TextKey, const TextPropertiesUpdate&) override { return refuse(); }
    CommandResult destroyEntity(EntityKey) override { return refuse(); }
    CommandResult setMeshProperties(MeshKey, const MeshPropertiesUpdate&) override {
        return refuse();
    }
    CommandResult setTextProperties(TextKey, const TextPropertiesUpdate&) override {
        return refuse();
    }
    CommandResult applyTransformation(MeshKey) override { return refuse(); }
    CommandResult applyGraphDiff(MeshKey, const GraphDiffView&) override { return refuse(); }

    static CommandError refusal() {
        return CommandError{ErrorCode::NotAllowed, "",
                            "this viewer shows a lecture: its world is a read-only copy of the "
                            "presenter's"};
    }

private:
    static CommandResult refuse() { return refusal(); }
};

class ViewerCore::Impl final : public net::SessionMessages {
public:
    explicit Impl(ViewerCoreOptions o) : options(std::move(o)) {
        history.setLog([this](const std::string& line) { viewerLog(LogLevel::Info, line); });
        history.setMemoryCap(options.historyBytes);
    }

    ViewerCoreOptions options;
    zmq::context_t context{1};
    std::optional<zmq::socket_t> socket;
    std::string endpoint;
    World world;
    History history{world};
    LogModel log;
    OperatorRegistry operators;
    PanelModel panels;
    Animator animator;
    StepGate steps;
    std::vector<VertexEditorSpec> editors;
    std::unordered_map<std::string, Peer> peers;
    std::map<SessionId, std::string> liveSessions;  // session -> routing id
    std::map<SessionId, SessionInfo> sessionInfo;   // recent sessions, live or not
    std::uint32_t nextSession = 1;
    ViewerHost* host = nullptr;
    net::FrameDecoder decoder;
    net::FrameEncoder encoder;
    Peer* current = nullptr;  // the sender while a frame is dispatched
    Clock::time_point now = Clock::now();
    std::uint64_t received = 0;
    std::uint64_t rejected = 0;
    std::uint64_t notifiedRevision = 0;
    std::uint64_t sentSelectionRevision = 0;
    std::optional<OperatorKey> previousActive;
    bool inCallback = false;
    std::unique_ptr<LecturePublisher> publisher;
    std::unique_ptr<LectureStudent> student;
    bool followPresenter = true;
    ReadOnlyWorld readOnly;

    // Lecture traffic after the clients' frames: a presenter's changes go out at once, a
    // student's updates come in; both log what their guards and checks had to say.
    void serveLecture() {
        try {
            serveLectureSockets();
        } catch (const zmq::error_t& e) {
            // EINTR from a signal, or a socket error: the next call tries again.
            viewerLog(LogLevel::Warning, std::string("lecture: ") + e.what());
        }
    }

    void serveLectureSockets() {
        if (publisher) {
            publisher->processIncoming();
            publisher->flush(Clock::now());
            for (std::string& line : publisher->takeLog())
                viewerLog(LogLevel::Warning, std::move(line));
        }
        if (student) {
            student->processIncoming(Clock::now());
            followCamera();
            for (std::string& line : student->takeLog())
                viewerLog(LogLevel::Info, std::move(line));
        }
    }

    void followCamera() {
        if (auto camera = student->takeCamera(); camera && followPresenter && host)
            host->setCamera(*camera, false);
    }

    // --- Sending -------------------------------------------------------------------------

    net::OutgoingHeader header(Peer& peer) { return {peer.session.value, ++peer.sendSeq}; }

    void send(Peer& peer, const std::string& bytes) {
        if (!socket || peer.local)
            return;
        zmq::message_t id(peer.routingId.data(), peer.routingId.size());
        zmq::message_t body(bytes.data(), bytes.size());
        try {
            // Never block the viewer on a slow or dead client: drop when its queue is full.
            if (!socket->send(id, zmq::send_flags::sndmore | zmq::send_flags::dontwait) ||
                !socket->send(body, zmq::send_flags::dontwait)) {
                return;
            }
        } catch (const zmq::error_t&) {
            return;  // EHOSTUNREACH: the peer is gone; its timeout cleans up
        }
        peer.lastSent = now;
    }

    void sendError(Peer& peer, std::uint64_t offendingSeq, const CommandError& error) {
        send(peer, encoder.error(header(peer), offendingSeq, error));
    }

    void reject(Peer& peer, std::uint64_t seq, const CommandError& error) {
        ++rejected;
        sendError(peer, seq, error);
        const std::string who = peer.name.empty() ? "an unknown connection" : "'" + peer.name + "'";
        appendLog(
            LogLevel::Error, peer.session, peer.name.empty() ? "viewer" : peer.name,
            "rejected message " + std::to_string(seq) + " from " + who + ": " + describe(error));
    }

    void appendLog(LogLevel level, SessionId session, std::string source, std::string text) {
        const LogEntry& entry = log.append(level, session, std::move(source), std::move(text));
        if (host)
            host->logAppended(entry);
    }

    void viewerLog(LogLevel level, std::string text) {
        appendLog(level, SessionId{}, "viewer", std::move(text));
    }

    // Every client hears of each selection change once, also of one the world made itself
    // (a selected mesh destroyed, selected vertices removed, a client's entities gone).
    void broadcastSelection() {
        sentSelectionRevision = world.selectionRevision();
        for (const auto& [session, routingId] : liveSessions) {
            if (Peer* peer = peerOf(session)) {
                send(*peer, encoder.event(header(*peer), SelectionChangedEvent{}, world));
            }
        }
    }

    void notifyWorld() {
        if (world.selectionRevision() != sentSelectionRevision) {
            broadcastSelection();
        }
        if (world.revision() != notifiedRevision) {
            notifiedRevision = world.revision();
            if (host)
                host->worldChanged();
        }
    }

    // --- Receiving -----------------------------------------------------------------------

    void drain() {
        if (!socket)
            return;
        for (;;) {
            zmq::message_t id;
            zmq::recv_result_t r;
            try {
                r = socket->recv(id, zmq::recv_flags::dontwait);
            } catch (const zmq::error_t&) {
                return;
            }
            if (!r)
                return;  // EAGAIN: nothing left (the edge-triggered fd is re-armed)
            std::vector<zmq::message_t> parts;
            bool more = id.more();
            while (more) {
                zmq::message_t part;
                if (!socket->recv(part, zmq::recv_flags::dontwait))
                    break;
                more = part.more();
                parts.push_back(std::move(part));
            }
            now = Clock::now();
            handleFrame(std::string(static_cast<const char*>(id.data()), id.size()), parts);
            sendDueHeartbeats();
        }
    }

    // Between the frames of a long backlog (a large graph arriving in chunks) the event
    // loop does not tick, so heartbeats that fell due go out here: clients keep seeing a
    // live viewer while it is busy applying their data.
    void sendDueHeartbeats() {
        for (auto& entry : peers) {
            Peer& peer = entry.second;
            if (peer.session && !peer.local && now - peer.lastSent >= options.heartbeatInterval)
                send(peer, encoder.heartbeat(header(peer)));
        }
    }

    void handleFrame(const std::string& routingId, std::vector<zmq::message_t>& parts) {
        ++received;
        auto [it, inserted] = peers.try_emplace(routingId);
        Peer& peer = it->second;
        if (inserted) {
            peer.routingId = routingId;
            peer.lastSent = now;
        }
        peer.lastReceived = now;
        if (parts.size() != 1) {
            reject(peer, 0,
                   {ErrorCode::Malformed, "",
                    "a message must be exactly one frame, got " + std::to_string(parts.size())});
            return;
        }
        const zmq::message_t& frame = parts[0];
        if (frame.size() > options.maxFrameBytes) {
            reject(peer, 0,
                   {ErrorCode::FrameTooLarge, "",
                    "frame of " + std::to_string(frame.size()) + " bytes exceeds the limit of " +
                        std::to_string(options.maxFrameBytes)});
            return;
        }
        net::FrameHeader h;
        const auto* bytes = static_cast<const std::uint8_t*>(frame.data());
        if (auto e = decoder.parse({bytes, frame.size()}, &h)) {
            reject(peer, 0, *e);
            return;
        }
        if (h.body == net::BodyKind::Hello) {
            handleHello(peer, h);
            return;
        }
        if (!peer.session) {
            // Usually a client of a previous viewer run: it will handshake again.
            ++rejected;
            sendError(
                peer, h.seq,
                {ErrorCode::NoHandshake, "", "send Hello first (the viewer may have restarted)"});
            if (!peer.warnedNoHandshake) {
                peer.warnedNoHandshake = true;
                viewerLog(LogLevel::Warning,
                          "dropped messages from a connection that did not send Hello");
            }
            return;
        }
        if (h.session != peer.session.value) {
            reject(peer, h.seq,
                   {ErrorCode::NotAllowed, "session",
                    "session " + std::to_string(h.session) + " but this connection is session " +
                        std::to_string(peer.session.value)});
            return;
        }
        if (h.seq <= peer.lastSeq) {
            reject(peer, h.seq,
                   {ErrorCode::OutOfRange, "seq",
                    "sequence number " + std::to_string(h.seq) + " does not follow " +
                        std::to_string(peer.lastSeq)});
            return;
        }
        peer.lastSeq = h.seq;
        dispatchParsed(peer, h.seq);
    }

    // Validates and applies the frame the decoder parsed last, from `peer`'s session.
    // Returns false when it was rejected.
    bool dispatchParsed(Peer& peer, std::uint64_t seq) {
        current = &peer;
        CommandResult result;
        try {
            // A student's world is the presenter's copy: its clients may only look.
            result = decoder.dispatch(
                peer.instance, student ? static_cast<WorldCommands&>(readOnly) : world, *this);
        } catch (const std::exception& e) {
            // Allocation failure on a huge (but in-limit) message, or a bug: never crash.
            result =
                CommandError{ErrorCode::Internal, "", std::string("internal error: ") + e.what()};
        }
        current = nullptr;
        if (result) {
            reject(peer, seq, *result);
        }
        if (peer.closing) {
            const std::string routingId = peer.routingId;
            peers.erase(routingId);
        }
        return !result;
    }

    SessionId openLocalSession(const std::string& clientName, Clock::time_point t) {
        now = std::max(now, t);
        const SessionId session{nextSession++};
        // A zero first byte: ZeroMQ reserves such routing ids, so no socket peer has one.
        std::string routingId("\0local-", 7);
        routingId += std::to_string(session.value);
        Peer& peer = peers[routingId];
        peer.routingId = routingId;
        peer.session = session;
        // Fixed per session ("local" and its number), so a playback is deterministic.
        peer.instance = ClientInstance{0x6c6f63616c000000ull | session.value};
        peer.name = clientName.empty() ? "client" : clientName;
        peer.local = true;
        peer.lastReceived = peer.lastSent = now;
        world.clientConnected(peer.instance, peer.name);
        liveSessions[session] = routingId;
        sessionInfo[session] = SessionInfo{session, peer.instance, peer.name, true};
        viewerLog(LogLevel::Info, "client '" + peer.name + "' played from a recording (session " +
                                      std::to_string(session.value) + ")");
        if (host)
            host->connectionsChanged();
        return session;
    }

    bool deliverLocal(SessionId session, std::span<const std::uint8_t> envelope,
                      Clock::time_point t) {
        Peer* peer = peerOf(session);
        if (!peer || !peer->local)
            return false;
        now = std::max(now, t);
        ++received;
        peer->lastReceived = now;
        const std::uint64_t seq = ++peer->lastSeq;
        if (envelope.size() > options.maxFrameBytes) {
            reject(*peer, seq,
                   {ErrorCode::FrameTooLarge, "",
                    "frame of " + std::to_string(envelope.size()) + " bytes exceeds the limit of " +
                        std::to_string(options.maxFrameBytes)});
            return false;
        }
        net::FrameHeader h;
        if (auto e = decoder.parse(envelope, &h)) {
            reject(*peer, seq, *e);
            return false;
        }
        if (h.body != net::BodyKind::World && h.body != net::BodyKind::Session &&
            h.body != net::BodyKind::Heartbeat && h.body != net::BodyKind::Goodbye) {
            reject(
                *peer, seq,
                {ErrorCode::NotAllowed, "",
                 std::string("a recorded ") + h.bodyName + " is not a client's message to play"});
            return false;
        }
        const bool applied = dispatchParsed(*peer, seq);
        notifyWorld();
        return applied;
    }

    void handleHello(Peer& peer, const net::FrameHeader& h) {
        const net::HelloMessage hello = decoder.hello();
        if (peer.session) {
            endSession(peer, "it started a new handshake");
        }
        auto refuse = [&](const std::string& reason) {
            send(peer, encoder.refused({0, ++peer.sendSeq}, reason));
            viewerLog(LogLevel::Warning, "refused client '" + hello.clientName + "': " + reason);
        };
        if (hello.protocolMajor != 1) {
            refuse("the client speaks nubuck.v" + std::to_string(hello.protocolMajor) + "." +
                   std::to_string(hello.protocolMinor) +
                   ", this viewer speaks nubuck.v1.0 (protocol major versions must match)");
            return;
        }
        if (hello.instance.value == 0) {
            refuse("client_instance must be a non-zero random number");
            return;
        }
        if (hello.role == net::PeerRole::StudentViewer) {
            refuse("student viewers join a lecture (nubuck --join), not the client endpoint");
            return;
        }
        if (!sameToken(hello.accessToken, options.accessToken)) {
            refuse(hello.accessToken.empty()
                       ? "this viewer wants an access token (set NUBUCK_TOKEN to the one it was "
                         "started with)"
                       : "wrong access token");
            return;
        }
        // Another live connection of the same client process: it reconnected before its
        // old connection timed out. The old one is over.
        for (auto it = peers.begin(); it != peers.end(); ++it) {
            Peer& other = it->second;
            if (&other != &peer && other.session && other.instance == hello.instance) {
                endSession(other, "the client connected again");
                other.closing = true;
            }
        }
        std::erase_if(peers, [&](const auto& entry) {
            return entry.second.closing && &entry.second != &peer;
        });
        // A student's world and its client records are the presenter's: its own clients
        // (which only query) leave both alone.
        if (hello.resync && !student) {
            world.removeClientEntities(hello.instance);
        }
        peer.session = SessionId{nextSession++};
        peer.instance = hello.instance;
        peer.name = hello.clientName.empty() ? "client" : hello.clientName;
        peer.lastSeq = h.seq;
        peer.sendSeq = 0;
        if (!student)
            world.clientConnected(peer.instance, peer.name);
        liveSessions[peer.session] = peer.routingId;
        sessionInfo[peer.session] = SessionInfo{peer.session, peer.instance, peer.name, true};
        while (sessionInfo.size() > 256) {
            auto oldest = std::find_if(sessionInfo.begin(), sessionInfo.end(),
                                       [](const auto& e) { return !e.second.connected; });
            if (oldest == sessionInfo.end())
                break;
            sessionInfo.erase(oldest);
        }
        const net::WireLimits limits{options.maxFrameBytes,
                                     std::uint32_t(options.heartbeatInterval.count()),
                                     std::uint32_t(options.heartbeatTimeout.count()),
                                     std::uint32_t(options.maxQueuedFrames)};
        send(peer, encoder.welcome(header(peer), limits, options.viewerName));
        viewerLog(LogLevel::Info, "client '" + peer.name + "' connected (session " +
                                      std::to_string(peer.session.value) +
                                      (hello.resync ? ", resynchronizing)" : ")"));
        if (host)
            host->connectionsChanged();
    }

    // Ends a peer's session; its entities stay in the world, marked disconnected.
    void endSession(Peer& peer, const std::string& reason) {
        const SessionId session = peer.session;
        if (!session)
            return;
        liveSessions.erase(session);
        history.sessionEnded(session);
        if (auto it = sessionInfo.find(session); it != sessionInfo.end()) {
            it->second.connected = false;
        }
        const bool otherLive = std::any_of(peers.begin(), peers.end(), [&](const auto& e) {
            return &e.second != &peer && e.second.session && e.second.instance == peer.instance;
        });
        if (!otherLive && !student) {
            world.clientDisconnected(peer.instance);
        }
        const bool hadOperators =
            std::any_of(operators.operators().begin(), operators.operators().end(),
                        [&](const auto& e) { return e.first.session == session; });
        operators.removeSession(session);
        if (previousActive && previousActive->session == session)
            previousActive.reset();
        panels.removeSession(session);
        std::erase_if(editors, [&](const VertexEditorSpec& e) { return e.session == session; });
        steps.removeSession(session);
        animator.removeSession(session);
        peer.session = SessionId{};
        viewerLog(LogLevel::Info, "client '" + peer.name + "' disconnected (session " +
                                      std::to_string(session.value) + "): " + reason);
        if (host) {
            host->clientDisconnected(session);
            if (hadOperators)
                host->operatorsChanged();
            host->connectionsChanged();
        }
    }

    Peer* peerOf(SessionId session) {
        auto it = liveSessions.find(session);
        if (it == liveSessions.end())
            return nullptr;
        auto p = peers.find(it->second);
        return p == peers.end() ? nullptr : &p->second;
    }

    void tick(Clock::time_point t) {
        drain();
        now = std::max(now, t);  // drain() may have run past t
        for (auto it = peers.begin(); it != peers.end();) {
            Peer& peer = it->second;
            if (!peer.local && now - peer.lastReceived > options.heartbeatTimeout) {
                if (peer.session)
                    endSession(peer, "no heartbeat for " +
                                         std::to_string(options.heartbeatTimeout.count()) + " ms");
                it = peers.erase(it);
                continue;
            }
            ++it;
        }
        sendDueHeartbeats();
        history.tick(now);
        if (publisher && host) {
            if (auto camera = host->camera())
                publisher->setCamera(*camera);
            if (auto pointer = host->pointer())
                publisher->setPointer(*pointer);
        }
        if (student) {
            try {
                student->tick(now);
            } catch (const zmq::error_t& e) {
                viewerLog(LogLevel::Warning, std::string("lecture: ") + e.what());
            }
            followCamera();
        }
        serveLecture();
        const bool animating = animator.running();
        for (const AnimationBarrier& b : animator.advance(world, now)) {
            if (Peer* p = peerOf(b.session)) {
                send(*p,
                     encoder.event(header(*p), AnimationsDoneEvent{b.session, b.barrier}, world));
            }
        }
        // The animations' frames, with their times, for a step forward in the past.
        if (animating)
            history.frame(now);
        notifyWorld();
    }

    // --- SessionMessages -----------------------------------------------------------------

    SessionId sessionNow() const { return current->session; }

    CommandResult onHeartbeat() override { return std::nullopt; }

    CommandResult onGoodbye(const std::string& reason) override {
        endSession(*current, reason.empty() ? "said goodbye" : "said goodbye: " + reason);
        current->closing = true;
        return std::nullopt;
    }

    CommandResult onLog(LogLevel level, const std::string& text) override {
        appendLog(level, sessionNow(), current->name, text);
        return std::nullopt;
    }

    CommandResult onRegisterOperator(OperatorSpec spec) override {
        spec.key.session = sessionNow();
        if (operators.find(spec.key)) {
            return CommandError{
                ErrorCode::DuplicateId, "op",
                "operator " + std::to_string(spec.key.op) + " is registered already"};
        }
        operators.add(std::move(spec));
        if (host)
            host->operatorsChanged();
        return std::nullopt;
    }

    CommandResult onUnregisterOperator(std::uint32_t op) override {
        const OperatorKey key{sessionNow(), op};
        if (!operators.remove(key)) {
            return CommandError{ErrorCode::UnknownId, "op",
                                "operator " + std::to_string(op) + " is not registered"};
        }
        if (panels.remove(key) && host)
            host->panelChanged(key);
        if (host)
            host->operatorsChanged();
        return std::nullopt;
    }

    CommandResult onOperatorFinished(const net::OperatorFinishedMessage& m) override {
        const OperatorKey key{sessionNow(), m.op};
        if (!operators.find(key)) {
            return CommandError{ErrorCode::UnknownId, "op",
                                "operator " + std::to_string(m.op) + " is not registered"};
        }
        if (operators.running() == key) {
            operators.setRunning(std::nullopt);  // the algorithm is done (or never ran)
        }
        if (m.declined) {
            if (operators.active() == key) {
                operators.setActive(previousActive);
            }
            previousActive.reset();
            appendLog(LogLevel::Info, sessionNow(), current->name,
                      "operator '" + operators.find(key)->label + "' declined" +
                          (m.reason.empty() ? std::string() : ": " + m.reason));
        }
        if (!m.declined && operators.active() == key) {
            finishPreempted(key);
        }
        if (host)
            host->operatorsChanged();
        return std::nullopt;
    }

    // The operator that was active before `taker` was invoked is asked to finish once
    // `taker` has accepted (a declining one leaves it active, unasked). An algorithm is
    // not asked: it blocks every invocation while it runs, so it had already ended.
    void finishPreempted(OperatorKey taker) {
        const std::optional<OperatorKey> preempted = std::exchange(previousActive, std::nullopt);
        if (!preempted || *preempted == taker)
            return;
        const OperatorSpec* spec = operators.find(*preempted);
        if (!spec || spec->kind == OperatorKind::Algorithm)
            return;
        if (Peer* p = peerOf(preempted->session))
            send(*p, encoder.event(header(*p), OperatorFinishRequestEvent{*preempted}, world));
    }

    CommandResult onDefinePanel(PanelSpec panel) override {
        panel.op.session = sessionNow();
        if (!operators.find(panel.op)) {
            return CommandError{ErrorCode::UnknownId, "op",
                                "operator " + std::to_string(panel.op.op) + " is not registered"};
        }
        const OperatorKey key = panel.op;
        panels.define(std::move(panel));
        if (host)
            host->panelChanged(key);
        return std::nullopt;
    }

    CommandResult onUpdateWidget(WidgetUpdate update) override {
        update.op.session = sessionNow();
        if (auto e = panels.update(update))
            return e;
        if (host)
            host->widgetUpdated(update);
        return std::nullopt;
    }

    CommandResult onEnableVertexEditor(VertexEditorSpec editor) override {
        if (student)
            return ReadOnlyWorld::refusal();
        editor.session = sessionNow();
        if (!world.mesh(editor.mesh)) {
            return CommandError{ErrorCode::UnknownId, "mesh",
                                "mesh " + std::to_string(editor.mesh.id) + " does not exist"};
        }
        std::erase_if(editors, [&](const VertexEditorSpec& e) { return e.mesh == editor.mesh; });
        if (editor.enabled)
            editors.push_back(editor);
        if (host)
            host->vertexEditorChanged(editor);
        return std::nullopt;
    }

    CommandResult onAnimation(AnimationSpec animation) override {
        if (student)
            return ReadOnlyWorld::refusal();
        animation.session = sessionNow();
        return animator.start(std::move(animation), world, now);
    }

    CommandResult onStopAnimation(std::uint32_t animation) override {
        return animator.stop(sessionNow(), animation, world);
    }

    CommandResult onWaitForAnimations(AnimationBarrier barrier) override {
        barrier.session = sessionNow();
        animator.addBarrier(std::move(barrier));
        // A barrier over animations that already ended is answered at once.
        for (const AnimationBarrier& b : animator.advance(world, now)) {
            if (Peer* p = peerOf(b.session)) {
                send(*p,
                     encoder.event(header(*p), AnimationsDoneEvent{b.session, b.barrier}, world));
            }
        }
        return std::nullopt;
    }

    CommandResult onStepCheckpoint(StepCheckpointInfo checkpoint) override {
        checkpoint.session = sessionNow();
        history.checkpoint(checkpoint, current->name);
        if (current->local)
            return std::nullopt;  // a played recording's checkpoint: nobody waits there
        if (const std::optional<StepMode> answer = steps.arrive(checkpoint)) {
            // The user granted NEXT_PHASE (same phase) or RUN to this client before.
            sendStepPermission(*current, checkpoint, *answer);
            return std::nullopt;
        }
        // Stored first, so the host sees it among the waiting checkpoints.
        const bool hostAnswers = host && host->stepCheckpointReached(checkpoint);
        if (checkpoint.wait && !hostAnswers) {
            // Nobody can press "step": let the algorithm run on.
            steps.drop(checkpoint.session, checkpoint.checkpoint);
            sendStepPermission(*current, checkpoint, StepMode::Run);
        }
        return std::nullopt;
    }

    void sendStepPermission(Peer& peer, const StepCheckpointInfo& checkpoint, StepMode mode) {
        send(peer,
             encoder.event(header(peer),
                           StepPermissionEvent{checkpoint.session, checkpoint.checkpoint, mode},
                           world));
    }

    CommandResult onQuery(const net::QueryMessage& q) override {
        Peer& peer = *current;
        std::visit(
            [&](const auto& kind) {
                using T = std::decay_t<decltype(kind)>;
                if constexpr (std::is_same_v<T, net::WorldHashQuery>) {
                    send(peer, encoder.worldHash(header(peer), q.query, world));
                } else if constexpr (std::is_same_v<T, net::SnapshotQuery>) {
                    send(peer, encoder.snapshot(header(peer), q.query, world, kind.entities));
                    encoder.releaseLargeBuffers();
                } else if constexpr (std::is_same_v<T, net::SelectionQuery>) {
                    send(peer, encoder.selection(header(peer), q.query, world));
                } else if constexpr (std::is_same_v<T, net::SyncQuery>) {
                    // Frames are applied in order on this thread: everything before is in.
                    send(peer, encoder.synced(header(peer), q.query, q.seq));
                    notifyWorld();
                    if (host)
                        host->clientSynced(peer.session);
                } else if constexpr (std::is_same_v<T, net::CameraQuery>) {
                    const auto camera = host ? host->camera() : std::nullopt;
                    send(peer, camera
                                   ? encoder.camera(header(peer), q.query, *camera)
                                   : encoder.queryError(header(peer), q.query,
                                                        "this viewer has no camera (no renderer)"));
                } else if constexpr (std::is_same_v<T, ScreenshotRequest>) {
                    ScreenshotResult result;
                    if (host) {
                        notifyWorld();
                        result = host->takeScreenshot(kind);
                    } else {
                        result.error =
                            "this viewer has no renderer (screenshots need a window or headless "
                            "rendering)";
                    }
                    send(peer, encoder.screenshot(header(peer), q.query, result));
                } else if constexpr (std::is_same_v<T, VideoRequest>) {
                    VideoResult result;
                    if (host) {
                        // The newest changes become a step, so the video reaches them.
                        if (history.hasOpenChanges())
                            history.closeStep(std::chrono::steady_clock::now());
                        notifyWorld();
                        result = host->saveVideo(kind, history);
                    } else {
                        result.error =
                            "this viewer has no renderer (videos need a window or headless "
                            "rendering)";
                    }
                    send(peer, encoder.video(header(peer), q.query, result));
                }
            },
            q.kind);
        return std::nullopt;
    }

    CommandResult onSetCamera(const net::SetCameraMessage& m) override {
        const std::string error = host ? host->setCamera(m.camera, m.frameScene)
                                       : std::string("this viewer has no camera (no renderer)");
        if (!error.empty()) {
            return CommandError{ErrorCode::Unsupported, "", error};
        }
        return std::nullopt;
    }
};

// --- ViewerCore -------------------------------------------------------------------------

ViewerCore::ViewerCore(ViewerCoreOptions options)
    : _impl(std::make_unique<Impl>(std::move(options))) {}

ViewerCore::~ViewerCore() {
    stop();
}

bool ViewerCore::start(std::string* error) {
    Impl& d = *_impl;
    if (d.socket)
        return true;
    try {
        zmq::socket_t socket(d.context, zmq::socket_type::router);
        socket.set(zmq::sockopt::router_mandatory, 1);
        socket.set(zmq::sockopt::linger, 100);
        socket.set(zmq::sockopt::sndhwm, d.options.maxQueuedFrames);
        socket.set(zmq::sockopt::rcvhwm, d.options.maxQueuedFrames);
        // The hard cap: a peer sending more than twice the frame limit is cut off.
        socket.set(zmq::sockopt::maxmsgsize, std::int64_t(d.options.maxFrameBytes) * 2);
        if (!d.options.curveSecretKey.empty()) {
            socket.set(zmq::sockopt::curve_server, true);
            socket.set(zmq::sockopt::curve_secretkey, d.options.curveSecretKey);
        }
        socket.bind(d.options.endpoint);
        d.endpoint = socket.get(zmq::sockopt::last_endpoint);
        d.socket.emplace(std::move(socket));
    } catch (const zmq::error_t& e) {
        if (error)
            *error = "cannot listen on " + d.options.endpoint + ": " + e.what();
        return false;
    }
    d.viewerLog(LogLevel::Info, "listening on " + d.endpoint);
    std::string why;
    if (d.options.lecture && !startLecture(*d.options.lecture, &why)) {
        stop();
        if (error)
            *error = why;
        return false;
    }
    if (d.options.join) {
        d.student = std::make_unique<LectureStudent>(d.world, *d.options.join);
        if (const Result<> joined = d.student->start(); !joined) {
            d.student.reset();
            stop();
            if (error)
                *error = joined.error();
            return false;
        }
        d.viewerLog(LogLevel::Info, "joining the lecture at " + d.options.join->address.endpoint);
    }
    return true;
}

void ViewerCore::stop() {
    Impl& d = *_impl;
    d.publisher.reset();
    d.student.reset();
    if (!d.socket)
        return;
    d.socket->close();
    d.socket.reset();
}

bool ViewerCore::running() const {
    return _impl->socket.has_value();
}
std::string ViewerCore::endpoint() const {
    return _impl->endpoint;
}

int ViewerCore::pollFd() const {
    if (!_impl->socket)
        return -1;
    return int(_impl->socket->get(zmq::sockopt::fd));
}

void ViewerCore::processIncoming() {
    _impl->drain();
    _impl->serveLecture();
    _impl->notifyWorld();
}

bool ViewerCore::startLecture(LectureOptions options, std::string* error) {
    Impl& d = *_impl;
    if (d.student) {
        *error = "this viewer shows a lecture; it cannot present one as well";
        return false;
    }
    if (d.publisher) {
        *error = "this viewer presents a lecture already (students join with: " +
                 d.publisher->joinLine() + ")";
        return false;
    }
    options.presenterName = d.options.viewerName;
    const std::string endpoint = options.endpoint;
    auto publisher = std::make_unique<LecturePublisher>(d.world, std::move(options));
    if (const Result<> published = publisher->start(); !published) {
        *error = published.error();
        return false;
    }
    d.publisher = std::move(publisher);
    d.viewerLog(LogLevel::Info, "lecture on " + endpoint +
                                    "; students join with: nubuck --join \"" +
                                    d.publisher->joinLine() + "\"");
    return true;
}

std::vector<int> ViewerCore::lecturePollFds() const {
    std::vector<int> fds;
    if (_impl->publisher)
        fds.push_back(_impl->publisher->pollFd());
    if (_impl->student)
        fds = _impl->student->pollFds();
    return fds;
}

std::string ViewerCore::lectureJoinLine() const {
    return _impl->publisher ? _impl->publisher->joinLine() : std::string();
}

LectureGuard* ViewerCore::lectureGuard() {
    return _impl->publisher ? _impl->publisher->guard() : nullptr;
}

std::optional<LectureStatus> ViewerCore::joinedLecture() const {
    if (!_impl->student)
        return std::nullopt;
    return _impl->student->status();
}

void ViewerCore::setFollowPresenter(bool follow) {
    _impl->followPresenter = follow;
    if (follow && _impl->student && _impl->host) {
        if (auto camera = _impl->student->camera())
            _impl->host->setCamera(*camera, false);
    }
}

std::optional<PointerState> ViewerCore::presenterPointer() const {
    if (!_impl->student)
        return std::nullopt;
    return _impl->student->pointer();
}

bool ViewerCore::followPresenter() const {
    return _impl->followPresenter;
}

void ViewerCore::tick(std::chrono::steady_clock::time_point now) {
    _impl->tick(now);
}

SessionId ViewerCore::openLocalSession(const std::string& clientName,
                                       std::chrono::steady_clock::time_point now) {
    return _impl->openLocalSession(clientName, now);
}

bool ViewerCore::deliverLocal(SessionId session, std::span<const std::uint8_t> envelope,
                              std::chrono::steady_clock::time_point now) {
    return _impl->deliverLocal(session, envelope, now);
}

World& ViewerCore::world() {
    return _impl->world;
}
void ViewerCore::finishAnimationsWaitedFor(SessionId session) {
    _impl->animator.finishWaitedFor(session, _impl->world);
}

const World& ViewerCore::shownWorld() const {
    return _impl->history.shownWorld();
}
History& ViewerCore::history() {
    return _impl->history;
}
const History& ViewerCore::history() const {
    return _impl->history;
}
const World& ViewerCore::world() const {
    return _impl->world;
}
const LogModel& ViewerCore::log() const {
    return _impl->log;
}
const OperatorRegistry& ViewerCore::operators() const {
    return _impl->operators;
}
const PanelModel& ViewerCore::panels() const {
    return _impl->panels;
}
const std::vector<AnimationSpec>& ViewerCore::animations() const {
    return _impl->animator.animations();
}
const std::vector<StepCheckpointInfo>& ViewerCore::pendingCheckpoints() const {
    return _impl->steps.waiting();
}
const std::vector<VertexEditorSpec>& ViewerCore::vertexEditors() const {
    return _impl->editors;
}

std::vector<SessionInfo> ViewerCore::sessions() const {
    std::vector<SessionInfo> result;
    for (const auto& [id, info] : _impl->sessionInfo)
        result.push_back(info);
    return result;
}

void ViewerCore::setHost(ViewerHost* host) {
    _impl->host = host;
}

void ViewerCore::logMessage(LogLevel level, std::string text) {
    _impl->viewerLog(level, std::move(text));
}

std::uint64_t ViewerCore::framesReceived() const {
    return _impl->received;
}
std::uint64_t ViewerCore::framesRejected() const {
    return _impl->rejected;
}

bool ViewerCore::sendEvent(const ViewerEvent& event, std::string* error) {
    Impl& d = *_impl;
    auto fail = [&](std::string why) {
        if (error)
            *error = std::move(why);
        return false;
    };
    auto sendTo = [&](SessionId session) {
        Peer* peer = d.peerOf(session);
        if (!peer)
            return fail("session " + std::to_string(session.value) + " is not connected");
        d.send(*peer, d.encoder.event(d.header(*peer), event, d.world));
        return true;
    };
    auto needOperator = [&](OperatorKey op) { return d.operators.find(op) != nullptr; };
    // The past is shown read-only: what would change the world waits for "Back to live".
    const bool changesWorld = std::holds_alternative<OperatorInvokedEvent>(event) ||
                              std::holds_alternative<VertexEditedEvent>(event) ||
                              std::holds_alternative<MouseEventData>(event) ||
                              std::holds_alternative<KeyEventData>(event) ||
                              std::holds_alternative<WidgetEventData>(event);
    if (changesWorld && d.history.shownPosition())
        return fail(pastRefusal(*d.history.shownPosition()));
    return std::visit(
        [&](const auto& ev) -> bool {
            using T = std::decay_t<decltype(ev)>;
            if constexpr (std::is_same_v<T, OperatorInvokedEvent>) {
                const OperatorSpec* spec = d.operators.find(ev.op);
                if (!spec)
                    return fail("no such operator");
                if (!d.operators.canInvoke(ev.op))
                    return fail("the algorithm '" +
                                d.operators.find(*d.operators.running())->label +
                                "' is running: pop it first");
                d.previousActive = d.operators.active();
                d.operators.setActive(ev.op);
                if (spec->kind == OperatorKind::Algorithm)
                    d.operators.setRunning(ev.op);
                if (d.host)
                    d.host->operatorsChanged();
                return sendTo(ev.op.session);
            } else if constexpr (std::is_same_v<T, OperatorFinishRequestEvent>) {
                if (!needOperator(ev.op))
                    return fail("no such operator");
                // Popping does not wait for the client: the viewer is free at once.
                if (d.operators.running() == ev.op)
                    d.operators.setRunning(std::nullopt);
                const bool wasActive = d.operators.active() == ev.op;
                if (wasActive)
                    d.operators.setActive(std::nullopt);
                if (d.host)
                    d.host->operatorsChanged();
                const bool sent = sendTo(ev.op.session);
                if (wasActive)
                    d.finishPreempted(ev.op);  // it had taken over: that one ends too
                return sent;
            } else if constexpr (std::is_same_v<T, WidgetEventData>) {
                if (!d.panels.find(ev.op))
                    return fail("the operator has no panel");
                return sendTo(ev.op.session);
            } else if constexpr (std::is_same_v<T, MouseEventData> ||
                                 std::is_same_v<T, KeyEventData>) {
                const auto active = d.operators.active();
                if (!active)
                    return fail("no active operator receives input");
                return sendTo(active->session);
            } else if constexpr (std::is_same_v<T, SelectionChangedEvent>) {
                d.broadcastSelection();
                return true;
            } else if constexpr (std::is_same_v<T, VertexEditedEvent>) {
                auto it =
                    std::find_if(d.editors.begin(), d.editors.end(),
                                 [&](const VertexEditorSpec& e) { return e.mesh == ev.mesh; });
                if (it == d.editors.end())
                    return fail("no vertex editor is enabled on this mesh");
                return sendTo(it->session);
            } else if constexpr (std::is_same_v<T, AnimationsDoneEvent>) {
                return sendTo(ev.session);
            } else if constexpr (std::is_same_v<T, StepPermissionEvent>) {
                if (!d.steps.grant(ev.session, ev.checkpoint, ev.mode))
                    return fail("checkpoint " + std::to_string(ev.checkpoint) + " of session " +
                                std::to_string(ev.session.value) + " does not wait");
                return sendTo(ev.session);
            }
        },
        event);
}

}  // namespace nb::viewer
