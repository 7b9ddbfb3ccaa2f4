#pragma once

#include <vector>

#include "builtin_operator.h"

namespace nb::ops {

// The editing operators of the Object and Vertex menus. They change meshes in place, so
// they work on what the protocol lets this client change: its own meshes (ids it created;
// DestroyEntity, SetMeshProperties, ApplyTransformation and GraphDiff address only the
// sender's entities). On another client's mesh they decline, or skip it, with a log
// message that says so; Join makes an own copy of any meshes.

/// Object > Delete (X or Delete): destroys the selected meshes and texts of this host.
/// Selected entities of other clients stay, with a warning; with only those selected, or
/// nothing, it declines with the reason.
class DeleteOperator final : public BuiltinOperator {
public:
    OperatorSpec spec() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
};

/// Object > Join (J): one new mesh holding the graphs of the selected meshes (any
/// client's) in world coordinates, exact where the inputs are, colours kept. The inputs
/// stay.
class JoinOperator final : public BuiltinOperator {
public:
    OperatorSpec spec() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
    std::set<MeshId> resultMeshes() const override { return _made; }

private:
    std::set<MeshId> _made;
};

/// Object > Transform (T): a live panel of the selected meshes' world position and scale.
/// Each spin box change sets them on every selected mesh of this host at once; "Apply
/// transformation" bakes them into the vertex positions (ApplyTransformation) and resets
/// the panel to the identity. The panel starts from the first mesh's transform and follows
/// selection changes while the operator is active (with no own mesh selected it moves
/// nothing and says why in its status line).
class TransformOperator final : public BuiltinOperator {
public:
    OperatorSpec spec() const override;
    Panel panel() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
    void widgetChanged(OperatorContext& context, const WidgetEvent& event) override;
    void selectionChanged(OperatorContext& context, const Selection& selection) override;
    void finish(OperatorContext& /*context*/) override { _targets.clear(); }

private:
    // Finds the own selected meshes; returns the reason when there are none.
    std::string retarget(OperatorContext& context, const Selection& selection);
    void showValues(OperatorContext& context);

    std::vector<MeshId> _targets;
    nb::Vec3 _position{0, 0, 0};
    nb::Vec3 _scale{1, 1, 1};
};

/// Vertex > Merge Vertices (M): with exactly two vertices of one mesh of this host
/// selected (edit mode), merges the second selected into the first (mergeVertices: the
/// first keeps its position, incident faces are kept). Declines with the reason for any
/// other selection, and for another client's mesh.
class MergeVerticesOperator final : public BuiltinOperator {
public:
    OperatorSpec spec() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
};

}  // namespace nb::ops
