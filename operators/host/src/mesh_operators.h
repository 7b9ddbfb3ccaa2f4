#pragma once

#include <optional>

#include "builtin_operator.h"
#include "nb/ops/algorithms.h"
#include "nb/ops/operator_paths.h"

namespace nb::ops {

/// The shared behaviour of the mesh operators that compute a structure from the selected
/// meshes' points (Convex Hull, Delaunay Triangulation, Voronoi Diagram): invoke declines
/// with a reason when nothing usable is selected; otherwise the result appears at once in a
/// new mesh, and while the operator is active every panel change and every selection change
/// recomputes it in place (its own result meshes are never taken as input). Degenerate
/// input (too few points, collinear, coplanar) gives the lower-dimensional result with a
/// log message, never an error.
class PointsToMeshOperator : public BuiltinOperator {
public:
    InvokeOutcome invoke(OperatorContext& context) override;
    void widgetChanged(OperatorContext& context, const WidgetEvent& event) override;
    void selectionChanged(OperatorContext& context, const Selection& selection) override;
    std::set<MeshId> resultMeshes() const override { return _made; }

protected:
    PointsToMeshOperator(std::string resultName, RenderMode mode) : _result(resultName, mode) {
        _name = std::move(resultName);
    }
    virtual OperatorOutput compute(const PointSet& points) const = 0;
    /// Applies a panel change; returns false for widgets it does not know.
    virtual bool applyWidget(const WidgetEvent& event) = 0;

    Kernel _kernel = Kernel::Exact;

private:
    void recompute(OperatorContext& context);

    std::string _name;
    ResultMesh _result;
    std::optional<PointSet> _input;
    std::set<MeshId> _made;
};

/// Object > Convex Hull: the 3-D hull with the exact kernel (or Epick), coplanar triangles
/// merged into polygonal faces.
class ConvexHullOperator final : public PointsToMeshOperator {
public:
    ConvexHullOperator() : PointsToMeshOperator("Convex Hull", RenderMode::All) {}
    OperatorSpec spec() const override;
    Panel panel() const override;

private:
    OperatorOutput compute(const PointSet& points) const override;
    bool applyWidget(const WidgetEvent& event) override;
};

/// Object > Delaunay Triangulation: of the selected points projected to the xy-plane.
class DelaunayOperator final : public PointsToMeshOperator {
public:
    DelaunayOperator()
        : PointsToMeshOperator("Delaunay Triangulation", RenderMode::Vertices | RenderMode::Edges) {
    }
    OperatorSpec spec() const override;
    Panel panel() const override;

private:
    OperatorOutput compute(const PointSet& points) const override;
    bool applyWidget(const WidgetEvent& event) override;
};

/// Object > Voronoi Diagram: bounded, cells coloured, of the points projected to xy; exact.
class VoronoiOperator final : public PointsToMeshOperator {
public:
    VoronoiOperator() : PointsToMeshOperator("Voronoi Diagram", RenderMode::All) {}
    OperatorSpec spec() const override;
    Panel panel() const override;

private:
    OperatorOutput compute(const PointSet& points) const override;
    bool applyWidget(const WidgetEvent& event) override;

    double _margin = 0.25;
};

/// Object > Delaunay 3D: the 3-D Delaunay triangulation of the selected points as exploding
/// simplices: every tetrahedron is its own coloured solid, and the Explode slider moves
/// them apart from the centre, live, to show the inside of the triangulation. Moving the
/// slider re-uses the triangulation; only a new input or kernel triangulates again.
class Delaunay3Operator final : public PointsToMeshOperator {
public:
    Delaunay3Operator()
        : PointsToMeshOperator("Delaunay 3D", RenderMode::Edges | RenderMode::Faces) {}
    OperatorSpec spec() const override;
    Panel panel() const override;

private:
    OperatorOutput compute(const PointSet& points) const override;
    bool applyWidget(const WidgetEvent& event) override;

    double _explodePercent = 30.0;
    // The last triangulation and what it was made from (compute() is called per change).
    mutable std::optional<TetrahedralizationResult> _cells;
    mutable PointSet _cellsInput;
    mutable Kernel _cellsKernel = Kernel::Exact;
};

}  // namespace nb::ops
