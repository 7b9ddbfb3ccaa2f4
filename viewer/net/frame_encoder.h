#pragma once
// Encodes the viewer's frames (handshake replies, errors, heartbeats, query replies,
// events) into serialized nubuck.v1.Envelopes. With the decoder, the only place that
// sees protobuf types.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "viewer/world/host_requests.h"
#include "viewer/world/viewer_event.h"
#include "viewer/world/world.h"

namespace nb::viewer::net {

struct OutgoingHeader {
    std::uint32_t session = 0;
    std::uint64_t seq = 0;
};

struct WireLimits {
    std::uint32_t maxFrameBytes = 0;
    std::uint32_t heartbeatIntervalMs = 0;
    std::uint32_t heartbeatTimeoutMs = 0;
    std::uint32_t maxQueuedFrames = 0;
};

class FrameEncoder {
public:
    FrameEncoder();
    ~FrameEncoder();
    FrameEncoder(const FrameEncoder&) = delete;
    FrameEncoder& operator=(const FrameEncoder&) = delete;

    std::string welcome(OutgoingHeader header, const WireLimits& limits,
                        const std::string& viewerName);
    std::string refused(OutgoingHeader header, const std::string& reason);
    std::string error(OutgoingHeader header, std::uint64_t offendingSeq, const CommandError& error);
    std::string heartbeat(OutgoingHeader header);

    std::string queryError(OutgoingHeader header, std::uint32_t query, const std::string& error);
    std::string worldHash(OutgoingHeader header, std::uint32_t query, const World& world);
    // `entities` empty = the whole world; unknown entities are skipped. The bytes stay
    // valid until the next snapshot(): the encoder keeps its buffers for the next reply.
    const std::string& snapshot(OutgoingHeader header, std::uint32_t query, const World& world,
                                const std::vector<EntityKey>& entities);
    // Frees what the last snapshot() left beyond the memory kept for the next one (call
    // once its bytes are sent): a big world's snapshot does not stay resident.
    void releaseLargeBuffers();
    static constexpr std::size_t kKeptSnapshotBytes = std::size_t{16} << 20;
    std::string selection(OutgoingHeader header, std::uint32_t query, const World& world);
    std::string camera(OutgoingHeader header, std::uint32_t query, const CameraState& camera);
    std::string synced(OutgoingHeader header, std::uint32_t query, std::uint64_t seq);
    std::string screenshot(OutgoingHeader header, std::uint32_t query,
                           const ScreenshotResult& result);
    std::string video(OutgoingHeader header, std::uint32_t query, const VideoResult& result);

    // SelectionChanged events carry `world`'s current selection.
    std::string event(OutgoingHeader header, const ViewerEvent& event, const World& world);

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

}  // namespace nb::viewer::net
