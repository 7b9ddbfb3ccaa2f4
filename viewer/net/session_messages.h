#pragma once
// The messages of a client session that are not world commands (handshake, liveness,
// log, operators, panels, editors, animations, stepping, queries, camera), decoded into
// viewer-side types, and the interface the decoder delivers them to. ViewerCore
// implements it; tests and the fuzz entry implement small versions.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "viewer/world/animation_spec.h"
#include "viewer/world/host_requests.h"
#include "viewer/world/log_model.h"
#include "viewer/world/operator_registry.h"
#include "viewer/world/panel_spec.h"
#include "viewer/world/world_types.h"

namespace nb::viewer::net {

enum class PeerRole : std::uint8_t { Client = 1, OperatorHost = 2, StudentViewer = 3 };

struct HelloMessage {
    std::uint32_t protocolMajor = 0;
    std::uint32_t protocolMinor = 0;
    std::string clientName;
    ClientInstance instance;
    PeerRole role = PeerRole::Client;
    bool resync = false;
    std::string accessToken;
};

struct OperatorFinishedMessage {
    std::uint32_t op = 0;
    bool declined = false;
    std::string reason;
};

struct SelectionQuery {};
struct SnapshotQuery {
    std::vector<EntityKey> entities;  // owners resolved; empty = the whole world
};
struct WorldHashQuery {};
struct CameraQuery {};
struct SyncQuery {};

struct QueryMessage {
    std::uint32_t query = 0;
    std::uint64_t seq = 0;  // the envelope's sequence number (SyncQuery answers with it)
    std::variant<SelectionQuery, SnapshotQuery, WorldHashQuery, CameraQuery, SyncQuery,
                 ScreenshotRequest, VideoRequest>
        kind;
};

struct SetCameraMessage {
    CameraState camera;
    bool frameScene = false;
};

// Receives the decoded session messages of one client. The `session` and `op` keys in
// the specs are filled by the receiver (the decoder does not know the session number);
// the decoder sets OperatorKey::op and resolves owners (0 = the sender) into MeshKeys.
// A returned error is sent back to the client with the body's field prefix.
class SessionMessages {
public:
    virtual ~SessionMessages() = default;

    virtual CommandResult onHeartbeat() = 0;
    virtual CommandResult onGoodbye(const std::string& reason) = 0;
    virtual CommandResult onLog(LogLevel level, const std::string& text) = 0;
    virtual CommandResult onRegisterOperator(OperatorSpec spec) = 0;
    virtual CommandResult onUnregisterOperator(std::uint32_t op) = 0;
    virtual CommandResult onOperatorFinished(const OperatorFinishedMessage& message) = 0;
    virtual CommandResult onDefinePanel(PanelSpec panel) = 0;
    virtual CommandResult onUpdateWidget(WidgetUpdate update) = 0;
    virtual CommandResult onEnableVertexEditor(VertexEditorSpec editor) = 0;
    virtual CommandResult onAnimation(AnimationSpec animation) = 0;
    virtual CommandResult onStopAnimation(std::uint32_t animation) = 0;
    virtual CommandResult onWaitForAnimations(AnimationBarrier barrier) = 0;
    virtual CommandResult onStepCheckpoint(StepCheckpointInfo checkpoint) = 0;
    virtual CommandResult onQuery(const QueryMessage& query) = 0;
    virtual CommandResult onSetCamera(const SetCameraMessage& message) = 0;
};

}  // namespace nb::viewer::net
