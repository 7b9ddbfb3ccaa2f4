// nb::testing: the session's graph update path without a socket.
#include "nb/testing.h"

#include "graph_access.h"
#include "message_codec.h"
#include "session_state.h"

namespace nb::testing {

struct MeshUpdateEncoder::State {
    MeshId mesh;
    std::uint32_t session = 1;
    std::uint64_t seq = 0;
    detail::MeshRecord record;
};

MeshUpdateEncoder::MeshUpdateEncoder(MeshId mesh, std::uint32_t sessionNumber)
    : _state(std::make_unique<State>()) {
    _state->mesh = mesh;
    _state->session = sessionNumber;
}

MeshUpdateEncoder::~MeshUpdateEncoder() = default;

Result<std::vector<std::string>> MeshUpdateEncoder::update(Graph& graph) {
    State& s = *_state;
    auto bodies =
        detail::prepareMeshUpdate(s.record, s.mesh.value(), graph, detail::kMaxFrameBytes);
    if (!bodies)
        return bodies.error();
    std::vector<std::string> frames;
    for (const auto& body : bodies.value()) {
        frames.push_back(detail::stampFrame(s.session, ++s.seq, body));
    }
    return frames;
}

Result<std::size_t> MeshUpdateEncoder::updateBytes(Graph& graph) {
    auto frames = update(graph);
    if (!frames)
        return frames.error();
    std::size_t bytes = 0;
    for (const auto& f : frames.value())
        bytes += f.size();
    return bytes;
}

std::size_t rawPayloadBytes(const Graph& graph) {
    std::size_t bytes = graph.vertexCount() * 3 * sizeof(double);
    for (std::uint32_t f = 0; f < graph.faceIdBound(); ++f) {
        if (detail::GraphAccess::faceAlive(graph, f)) {
            bytes += detail::GraphAccess::cycle(graph, f).size() * sizeof(std::uint32_t);
        }
    }
    return bytes;
}

}  // namespace nb::testing
