/// \file
/// Hooks for tests and benchmarks: encode exactly what a session would send, without a
/// socket. Not part of the stable API.
/// \ingroup session
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nb/graph.h"
#include "nb/ids.h"
#include "nb/result.h"

namespace nb::testing {

/// \addtogroup session
/// @{

/// The wire frames (each a serialized envelope with session number and seq) that
/// `Session::updateMesh` would send for one mesh, using the same change tracking,
/// encoder and mirror as a session. One encoder per mesh.
class MeshUpdateEncoder {
public:
    /// An encoder for the mesh `mesh` of a session with this session number.
    explicit MeshUpdateEncoder(MeshId mesh = MeshId{1}, std::uint32_t sessionNumber = 1);
    ~MeshUpdateEncoder();
    MeshUpdateEncoder(const MeshUpdateEncoder&) = delete;
    MeshUpdateEncoder& operator=(const MeshUpdateEncoder&) = delete;

    /// Encodes the update and returns its frames (empty when nothing changed); marks
    /// `graph`'s changes as sent, as Session::updateMesh does.
    Result<std::vector<std::string>> update(Graph& graph);
    /// Like `update`, but returns only the total frame bytes (no copies kept).
    Result<std::size_t> updateBytes(Graph& graph);

private:
    struct State;
    std::unique_ptr<State> _state;
};

/// The raw payload of a graph: three doubles per vertex and one 32-bit index per face
/// corner (three per triangle).
std::size_t rawPayloadBytes(const Graph& graph);

/// @}

}  // namespace nb::testing
