#pragma once
// Decoding of the session bodies of an envelope (log, operators, panels, editors,
// animations, stepping, queries, camera). Private to viewer/net.

#include "nubuck/v1/envelope.pb.h"
#include "viewer/net/session_messages.h"

namespace nb::viewer::net {

// Validates the session body of `envelope` and delivers it to `session`. Error fields
// carry the body name ("define_panel.root.box.children[1].slider.minimum").
CommandResult decodeSessionBody(const nubuck::v1::Envelope& envelope, ClientInstance sender,
                                SessionMessages& session);

}  // namespace nb::viewer::net
