#pragma once
// Who hears of every change the world applies: the lecture publisher (which numbers the
// changes and sends them to students), and tests. The world calls its journal after a
// change has been applied completely, with the change as it was applied, so a journal
// costs O(change) and never sees a rejected command. Calls happen on the world's thread,
// inside the World call that made the change; a journal must not change the world.

#include <string>

#include "viewer/world/world_commands.h"

namespace nb::viewer {

// The WorldCommands calls are the applied commands (their results are ignored). Vertex
// moves of viewer-side tools arrive as graph diffs of moves.
class WorldJournal : public WorldCommands {
public:
    // A client connected or was renamed (clientConnected), or disconnected.
    virtual void clientChanged(ClientInstance client, const std::string& name, bool connected) = 0;
    // Every entity of `client` was destroyed (its resync).
    virtual void clientEntitiesRemoved(ClientInstance client) = 0;
    // A viewer-side tool (an animation) edits the mesh's graph directly after this call;
    // the changed slots are in the mesh's change journal from `revision` on.
    virtual void graphEdited(MeshKey mesh, std::uint64_t revision) = 0;
    // A graph is about to change through a command (a diff, a transformation): direct
    // edits heard of before must be read now, before their slots change meaning.
    virtual void beforeGraphChange() = 0;
    // A graph diff that passed validation is about to be applied to `mesh` (after
    // beforeGraphChange()); the graph still holds what it will change.
    virtual void beforeGraphDiff(MeshKey /*mesh*/, const GraphDiffView& /*diff*/) {}
    // Everything was removed (World::clear()).
    virtual void worldCleared() = 0;
};

}  // namespace nb::viewer
