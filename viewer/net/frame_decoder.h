#pragma once
// Decodes one client frame (a serialized nubuck.v1.Envelope), validates it and hands it
// to the targets: world commands to a WorldCommands, everything else to SessionMessages.
// Two steps, so the caller can check the handshake and sequence numbers in between:
// parse() reads the envelope, dispatch() validates and delivers the body.
//
// The decoder is the only place (with the encoder) that sees protobuf types. It reuses
// one envelope (an arena) across frames, so large graph diffs do not allocate afresh.
// Field paths in errors are complete: the body's name, then the path inside it
// ("graph_diff.added_faces.vertex_ids[7]").

#include <cstdint>
#include <memory>
#include <span>

#include "viewer/net/session_messages.h"
#include "viewer/world/world_commands.h"
#include "viewer/world/world_types.h"

namespace nb::viewer::net {

// Which body an envelope carries.
enum class BodyKind : std::uint8_t {
    None,
    Hello,
    Heartbeat,
    Goodbye,
    World,       // create/destroy/set properties/apply transformation/graph diff
    Session,     // log, operators, panels, editors, animations, stepping, queries, camera
    ViewerOnly,  // bodies only the viewer sends (welcome, refused, error, query reply, event)
};

struct FrameHeader {
    std::uint32_t session = 0;
    std::uint64_t seq = 0;
    BodyKind body = BodyKind::None;
    const char* bodyName = "";  // the envelope field name, e.g. "graph_diff"
};

class FrameDecoder {
public:
    FrameDecoder();
    ~FrameDecoder();
    FrameDecoder(const FrameDecoder&) = delete;
    FrameDecoder& operator=(const FrameDecoder&) = delete;

    // Parses `frame`. Returns a Malformed error when it is not an envelope.
    CommandResult parse(std::span<const std::uint8_t> frame, FrameHeader* header);

    // The Hello of the last parsed frame (expects header.body == BodyKind::Hello).
    HelloMessage hello() const;

    // Validates and delivers the body of the last parsed frame. `sender` resolves owner
    // fields that are 0. World bodies go to `world`, session bodies to `session`.
    CommandResult dispatch(ClientInstance sender, WorldCommands& world, SessionMessages& session);

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

}  // namespace nb::viewer::net
