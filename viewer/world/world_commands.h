#pragma once
// The command interface the net layer's decoder drives (the pbrt-v4 idea: one parser,
// several targets). The World implements it; a recorder or a test can too. Every command
// is validated by its target and either applied completely or rejected with a
// CommandError, leaving the target unchanged.

#include "viewer/world/entity_properties.h"
#include "viewer/world/graph_diff.h"
#include "viewer/world/world_types.h"

namespace nb::viewer {

class WorldCommands {
public:
    virtual ~WorldCommands() = default;

    virtual CommandResult createMesh(MeshKey mesh, const MeshPropertiesUpdate& properties) = 0;
    virtual CommandResult createText(TextKey text, const TextPropertiesUpdate& properties) = 0;
    virtual CommandResult destroyEntity(EntityKey entity) = 0;
    virtual CommandResult setMeshProperties(MeshKey mesh,
                                            const MeshPropertiesUpdate& properties) = 0;
    virtual CommandResult setTextProperties(TextKey text,
                                            const TextPropertiesUpdate& properties) = 0;
    virtual CommandResult applyTransformation(MeshKey mesh) = 0;
    // `diff` is only valid during the call.
    virtual CommandResult applyGraphDiff(MeshKey mesh, const GraphDiffView& diff) = 0;
};

}  // namespace nb::viewer
