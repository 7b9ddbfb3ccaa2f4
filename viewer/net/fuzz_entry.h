#pragma once
// Entry points for fuzzers and robustness tests: decode + validate + apply a frame to a
// world, exactly as the viewer core does after the handshake, without sockets.

#include <cstdint>
#include <span>

#include "viewer/world/world.h"

namespace nb::viewer::net {

// Processes one frame as if `sender` (already handshaken) had sent it: world bodies go to
// `world`, session bodies are decoded and validated and then dropped. Returns the error a
// client would get, or nothing when the frame was accepted.
CommandResult processFrame(std::span<const std::uint8_t> frame, World& world,
                           ClientInstance sender = ClientInstance{1});

// A libFuzzer-style entry: processes `frame` on a process-wide world (recreated now and
// then so it stays small) and checks the world's invariants afterwards (hash, snapshot
// encoding). Never throws; aborts only on a broken invariant.
void processFrameForFuzzing(std::span<const std::uint8_t> frame);

}  // namespace nb::viewer::net
