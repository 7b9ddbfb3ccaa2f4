// Every protocol message except graphs: nb types <-> envelope bodies. The only place
// (with graph_encoder.cpp and graph_decoder.cpp) that sees protobuf types.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "nb/animation.h"
#include "nb/camera.h"
#include "nb/connect_options.h"
#include "nb/element_kind.h"
#include "nb/events.h"
#include "nb/log_level.h"
#include "nb/mesh_properties.h"
#include "nb/operator_spec.h"
#include "nb/panel.h"
#include "nb/result.h"
#include "nb/selection.h"
#include "nb/snapshot.h"
#include "nb/text_properties.h"
#include "nb/video.h"

namespace nb::detail {

inline constexpr std::uint32_t kProtocolMajor = 1;
inline constexpr std::uint32_t kProtocolMinor = 1;
inline constexpr std::size_t kMaxFrameBytes = 64u << 20;
/// Room for the session and seq fields the I/O thread prepends.
inline constexpr std::size_t kFrameHeaderBytes = 16;

/// Prepends `Envelope.session` and `Envelope.seq` to a body (protobuf fields may come in
/// any order, so header + body is one valid envelope).
std::string stampFrame(std::uint32_t session, std::uint64_t seq, std::string_view body);

// --- client -> viewer bodies --------------------------------------------------------
std::string encodeHello(const std::string& clientName, ClientInstance instance, ClientRole role,
                        bool resync, const std::string& accessToken = {});
std::string encodeHeartbeat();
std::string encodeGoodbye(const std::string& reason);
std::string encodeCreateMesh(std::uint32_t mesh, const MeshProperties& properties);
std::string encodeCreateText(std::uint32_t text, const TextProperties& properties);
std::string encodeDestroy(EntityKind kind, std::uint32_t id);
std::string encodeSetMeshProperties(std::uint32_t mesh, const MeshProperties& properties);
std::string encodeSetTextProperties(std::uint32_t text, const TextProperties& properties);
std::string encodeApplyTransformation(std::uint32_t mesh);
std::string encodeLog(LogLevel level, std::string_view text);
std::string encodeRegisterOperator(std::uint32_t op, const OperatorSpec& spec);
std::string encodeUnregisterOperator(std::uint32_t op);
std::string encodeOperatorFinished(std::uint32_t op, bool declined, const std::string& reason);
std::string encodeDefinePanel(std::uint32_t op, const WidgetSpec& root);
std::string encodeUpdateWidget(std::uint32_t op, std::uint32_t widget, const WidgetUpdate& update);
std::string encodeEnableVertexEditor(std::uint32_t mesh, ClientInstance owner, bool enabled,
                                     std::uint32_t axisFlags, bool editModeOnly = false);
std::string encodeAnimation(std::uint32_t animation, const Animation& spec);
std::string encodeStopAnimation(std::uint32_t animation);
std::string encodeWaitForAnimations(std::uint32_t barrier, std::span<const AnimationId> animations);
std::string encodeStepCheckpoint(std::uint32_t checkpoint, const StepCheckpoint& spec, bool wait);
std::string encodeSetCamera(const Camera& camera, bool frameScene);

enum class QueryKind : std::uint8_t {
    Selection,
    Snapshot,
    WorldHash,
    Camera,
    Sync,
    Screenshot,
    Video
};
/// `entities` limits a snapshot query to those entities (empty: the whole world).
std::string encodeQuery(std::uint32_t query, QueryKind kind,
                        const ScreenshotRequest& screenshot = {},
                        std::span<const EntityRef> entities = {}, const VideoRequest& video = {});

// --- viewer -> client ---------------------------------------------------------------
struct WelcomeMessage {
    std::uint32_t session = 0;
    std::uint32_t protocolMajor = 0;
    std::uint32_t protocolMinor = 0;
    std::string viewerName;
    std::uint32_t maxFrameBytes = 0;
    std::uint32_t heartbeatIntervalMs = 0;
    std::uint32_t heartbeatTimeoutMs = 0;
};
struct RefusedMessage {
    std::string reason;
    std::uint32_t protocolMajor = 0;
    std::uint32_t protocolMinor = 0;
};
struct HeartbeatMessage {};
struct GoodbyeMessage {
    std::string reason;
};
struct ViewerErrorMessage {
    Error error;
    bool noHandshake = false;   ///< the viewer does not know this connection (restarted)
    std::uint32_t request = 0;  ///< set by the I/O thread: the request the error answers
};
using EventMessage = std::variant<OperatorInvokedEvent, OperatorFinishRequestEvent, WidgetEvent,
                                  MouseEvent, KeyEvent, SelectionChangedEvent, VertexEditedEvent,
                                  AnimationsDoneEvent, StepPermissionEvent>;
struct QueryReplyMessage {
    std::uint32_t query = 0;
    std::string error;
    std::variant<std::monostate, Selection, Snapshot, WorldHash, Camera, std::uint64_t, Screenshot,
                 Video>
        result;
};
using IncomingMessage =
    std::variant<WelcomeMessage, RefusedMessage, HeartbeatMessage, GoodbyeMessage,
                 ViewerErrorMessage, EventMessage, QueryReplyMessage>;

/// Decodes one frame from the viewer. Bodies the client does not expect from a viewer
/// (e.g. a Hello) and unparsable frames are protocol errors.
Result<IncomingMessage> decodeIncoming(std::string_view frame);

/// For a recorded outgoing body (nb/recording.h): the id of the step checkpoint it is,
/// when that checkpoint waits for the user; nullopt for anything else.
std::optional<std::uint32_t> waitingCheckpointOf(std::string_view body);
/// Whether a recorded body is a step checkpoint (waiting or not).
bool isStepCheckpoint(std::string_view body);
/// Whether a recorded body is a query (its answer went to the recorded session).
bool isQuery(std::string_view body);

}  // namespace nb::detail
