#include "mesh_operators.h"

#include <cmath>

#include "nb/ops/operator_ids.h"

namespace nb::ops {
namespace {

const std::vector<std::string> kKernelItems = {"Exact (Epeck)", "Inexact (Epick)"};

bool applyKernel(const WidgetEvent& event, Kernel& kernel) {
    if (event.widget.value() != widgets::kKernel) {
        return false;
    }
    std::optional<std::uint32_t> i;
    if (const auto* u = std::get_if<std::uint32_t>(&event.value)) {
        i = *u;
    } else if (const auto* d = std::get_if<double>(&event.value)) {
        i = *d >= 0 && *d < 2 ? std::optional<std::uint32_t>(static_cast<std::uint32_t>(*d))
                              : std::nullopt;
    }
    if (!i || *i > 1) {
        return false;
    }
    kernel = *i == 0 ? Kernel::Exact : Kernel::Inexact;
    return true;
}

}  // namespace

InvokeOutcome PointsToMeshOperator::invoke(OperatorContext& context) {
    auto points = context.selectedPoints(_made);
    if (auto* reason = std::get_if<std::string>(&points)) {
        return InvokeOutcome::declined(*reason);
    }
    _input = std::move(std::get<PointSet>(points));
    _result.reset();
    recompute(context);
    return InvokeOutcome::done();
}

void PointsToMeshOperator::widgetChanged(OperatorContext& context, const WidgetEvent& event) {
    if (applyWidget(event) && _input) {
        recompute(context);
    }
}

void PointsToMeshOperator::selectionChanged(OperatorContext& context, const Selection& selection) {
    auto points = context.selectedPoints(_made, selection);
    if (std::holds_alternative<std::string>(points)) {
        return;  // e.g. the user selected this operator's own result: keep showing it
    }
    _input = std::move(std::get<PointSet>(points));
    recompute(context);
}

void PointsToMeshOperator::recompute(OperatorContext& context) {
    auto out = compute(*_input);
    if (!out.message.empty()) {
        context.warning(_name + ": " + out.message);
    }
    _result.show(context.session(), out.graph);
    if (_result.mesh()) {
        _made.insert(*_result.mesh());
    }
    setStatus(context, WidgetId(widgets::kStatus), out.summary);
}

// ---- Convex Hull ------------------------------------------------------------------------

OperatorSpec ConvexHullOperator::spec() const {
    return {
        Menu::Object,
        "Convex Hull",
        "Ctrl+H",
        OperatorKind::Mesh,
        "",
        "3-D convex hull of the selected meshes' vertices (exact kernel), with polygonal faces"};
}

Panel ConvexHullOperator::panel() const {
    Panel p;
    p.comboBox(WidgetId(widgets::kKernel), "Kernel", kKernelItems, 0)
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

OperatorOutput ConvexHullOperator::compute(const PointSet& points) const {
    return convexHullOutput(points, _kernel);
}

bool ConvexHullOperator::applyWidget(const WidgetEvent& event) {
    return applyKernel(event, _kernel);
}

// ---- Delaunay ---------------------------------------------------------------------------

OperatorSpec DelaunayOperator::spec() const {
    return {Menu::Object,
            "Delaunay Triangulation",
            "Ctrl+D",
            OperatorKind::Mesh,
            "",
            "2-D Delaunay triangulation of the selected vertices projected to the xy-plane"};
}

Panel DelaunayOperator::panel() const {
    Panel p;
    p.comboBox(WidgetId(widgets::kKernel), "Kernel", kKernelItems, 0)
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

OperatorOutput DelaunayOperator::compute(const PointSet& points) const {
    return delaunayOutput(points, _kernel);
}

bool DelaunayOperator::applyWidget(const WidgetEvent& event) {
    return applyKernel(event, _kernel);
}

// ---- Voronoi ----------------------------------------------------------------------------

OperatorSpec VoronoiOperator::spec() const {
    return {Menu::Object,
            "Voronoi Diagram",
            "Ctrl+Shift+D",
            OperatorKind::Mesh,
            "",
            "Bounded 2-D Voronoi diagram (cells coloured) of the selected vertices in the "
            "xy-plane"};
}

Panel VoronoiOperator::panel() const {
    Panel p;
    p.decimalSpinBox(WidgetId(widgets::kVoronoiMargin), "Box margin", _margin, 0.01, 10.0, 0.05, 2)
        .tooltip("How far the clipping box extends beyond the sites, as a fraction of their extent")
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

OperatorOutput VoronoiOperator::compute(const PointSet& points) const {
    return voronoiOutput(points, Kernel::Exact, _margin);
}

bool VoronoiOperator::applyWidget(const WidgetEvent& event) {
    if (event.widget.value() != widgets::kVoronoiMargin) {
        return false;
    }
    const auto* d = std::get_if<double>(&event.value);
    if (!d || !std::isfinite(*d) || *d <= 0.0 || *d > 100.0) {
        return false;
    }
    _margin = *d;
    return true;
}

// ---- Delaunay 3D ------------------------------------------------------------------------

OperatorSpec Delaunay3Operator::spec() const {
    return {Menu::Object,
            "Delaunay 3D",
            "Ctrl+Alt+D",
            OperatorKind::Mesh,
            "",
            "3-D Delaunay triangulation of the selected vertices, its tetrahedra exploded apart"};
}

Panel Delaunay3Operator::panel() const {
    Panel p;
    p.comboBox(WidgetId(widgets::kKernel), "Kernel", kKernelItems, 0)
        .slider(WidgetId(widgets::kExplode), "Explode", _explodePercent, 0.0, 100.0, 1.0)
        .tooltip("How far the tetrahedra move apart (0: the triangulation whole)")
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

OperatorOutput Delaunay3Operator::compute(const PointSet& points) const {
    const bool same = _cells && _cellsKernel == _kernel &&
                      _cellsInput.positions == points.positions &&
                      _cellsInput.exact == points.exact;
    if (!same) {
        _cells = delaunay3(points, _kernel);
        _cellsInput = points;
        _cellsKernel = _kernel;
    }
    // At 100 % each tetrahedron moves one and a half times its centroid's distance out.
    const PolyMesh mesh = explodedTetrahedra(points, *_cells, 1.5 * _explodePercent / 100.0);
    OperatorOutput out{toGraph(mesh), _cells->message, {}};
    out.summary = std::to_string(_cells->cells.size()) + " tetrahedra of " +
                  std::to_string(points.size()) + " points";
    return out;
}

bool Delaunay3Operator::applyWidget(const WidgetEvent& event) {
    if (applyKernel(event, _kernel)) {
        return true;
    }
    if (event.widget.value() != widgets::kExplode) {
        return false;
    }
    const auto* d = std::get_if<double>(&event.value);
    if (!d || !std::isfinite(*d) || *d < 0.0 || *d > 100.0) {
        return false;
    }
    _explodePercent = *d;
    return true;
}

}  // namespace nb::ops
