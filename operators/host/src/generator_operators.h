#pragma once

#include "builtin_operator.h"
#include "nb/ops/graph_conversion.h"
#include "nb/ops/platonic_solids.h"
#include "nb/ops/random_points.h"

namespace nb::ops {

/// Scene > Random Points: a point set in a chosen domain, regenerated live as the panel
/// changes (domain, count, radius, seed). Each invocation makes a new mesh.
class RandomPointsOperator final : public BuiltinOperator {
public:
    OperatorSpec spec() const override;
    Panel panel() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
    void widgetChanged(OperatorContext& context, const WidgetEvent& event) override;
    std::set<MeshId> resultMeshes() const override;

private:
    void generate(OperatorContext& context);

    RandomPointsParams _params{PointDomain::Sphere, 100, 1.0, 1};
    ResultMesh _result{"Random Points", RenderMode::Vertices};
    PointGraph _points;  // what _result shows, kept so that a change sends only a diff
    std::set<MeshId> _made;
};

/// Scene > Platonic Solid: one of the five solids with exact coordinates and true
/// polygonal faces, updated live as the panel changes (kind, scale).
class PlatonicSolidOperator final : public BuiltinOperator {
public:
    OperatorSpec spec() const override;
    Panel panel() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
    void widgetChanged(OperatorContext& context, const WidgetEvent& event) override;
    std::set<MeshId> resultMeshes() const override;

private:
    void generate(OperatorContext& context);

    PlatonicSolid _solid = PlatonicSolid::Cube;
    std::string _scale = "1";
    ResultMesh _result{"Platonic Solid", RenderMode::All};
    std::set<MeshId> _made;
};

}  // namespace nb::ops
