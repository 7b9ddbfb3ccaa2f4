// detail::SessionState: everything a session created, as the viewer should have it.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "message_codec.h"
#include "nb/graph.h"
#include "nb/mesh_properties.h"
#include "nb/operator_spec.h"
#include "nb/panel.h"
#include "nb/text_properties.h"

namespace nb::detail {

struct MeshRecord {
    MeshProperties properties;  ///< union of everything set
    Graph mirror;               ///< the graph as the viewer has it
    bool graphSent = false;
    std::uint64_t sourceUid = 0;  ///< the graph object last sent, and its journal epoch
    std::uint64_t sourceEpoch = 0;
    std::uint32_t nextUpdate = 1;
    bool vertexEditor = false;
    std::uint32_t vertexEditorAxes = 0;
    bool vertexEditorEditModeOnly = false;
};

/// The graph update path of Session::updateMesh (also used by nb::testing): chooses the
/// delta (journal when `graph` is the object last sent and unchanged since by anyone
/// else, full when nothing was sent or the graph was cleared, comparison otherwise),
/// validates it, encodes it, checks every chunk against `maxFrameBytes`, and only then
/// advances the mirror and marks `graph`'s changes as sent. Returns the envelope bodies
/// (empty when nothing changed).
Result<std::vector<std::string>> prepareMeshUpdate(MeshRecord& record, std::uint32_t mesh,
                                                   Graph& graph, std::size_t maxFrameBytes);

/// An update encoded by beginMeshUpdate.
struct PreparedMeshUpdate {
    std::vector<std::string> chunks;  ///< envelope bodies, empty when nothing changed
    /// The update resets the mesh and the mirror has yet to become a copy of the graph
    /// (`record.mirror = graph`), which the caller does before `graph` may change again.
    bool mirrorCopyPending = false;
};

/// prepareMeshUpdate without the one step that costs O(graph) beyond the encoding: the
/// copy of a reset graph into the mirror. Session::updateMesh queues the chunks first and
/// copies while the viewer already applies them. `denseMoves`: the viewer takes dense
/// move blocks (protocol 1.1).
Result<PreparedMeshUpdate> beginMeshUpdate(MeshRecord& record, std::uint32_t mesh, Graph& graph,
                                           std::size_t maxFrameBytes, bool denseMoves = false);

struct OperatorRecord {
    OperatorSpec spec;
    std::optional<WidgetSpec> panel;
};

/// The session's copy of its world: written by the user's thread when it changes
/// something, read by the I/O thread to re-send everything after a (re)connect. Each
/// change bumps `version` under the mutex; frames carry the version they were made at,
/// so the I/O thread can drop queued frames that a re-send already covers (the Clone
/// pattern's snapshot + numbered updates).
class SessionState {
public:
    std::mutex mutex;
    std::uint64_t version = 0;
    std::map<std::uint32_t, MeshRecord> meshes;
    std::map<std::uint32_t, TextProperties> texts;
    std::map<std::uint32_t, OperatorRecord> operators;

    /// Frames that recreate everything, in dependency order. Expects the mutex held.
    std::vector<std::string> encodeAll();

    /// Mirrors ApplyTransformation: bakes world position/scale into the vertices
    /// (exactly for exact vertices). Expects the mutex held and the mesh to exist.
    void applyTransformation(std::uint32_t mesh);
    /// Mirrors the end state of an animation. Expects the mutex held.
    void applyAnimationTargets(const Animation& animation);
    /// Mirrors a widget change (from UpdateWidget or from the user's input).
    void applyWidgetValue(std::uint32_t op, std::uint32_t widget, const WidgetUpdate& update);
};

}  // namespace nb::detail
