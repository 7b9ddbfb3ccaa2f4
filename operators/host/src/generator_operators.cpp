#include "generator_operators.h"

#include <cmath>
#include <cstdio>

#include "nb/ops/operator_ids.h"
#include "nb/ops/operator_paths.h"
#include "nb/ops/rational_text.h"

namespace nb::ops {
namespace {

std::vector<std::string> names(auto const& array) {
    return {array.begin(), array.end()};
}

// Spin boxes report doubles; integer widgets must still get sane integers.
std::optional<double> number(const WidgetEvent& event) {
    if (const auto* d = std::get_if<double>(&event.value); d && std::isfinite(*d)) {
        return *d;
    }
    return std::nullopt;
}

std::optional<std::uint32_t> index(const WidgetEvent& event) {
    if (const auto* i = std::get_if<std::uint32_t>(&event.value)) {
        return *i;
    }
    if (const auto d = number(event); d && *d >= 0) {
        return static_cast<std::uint32_t>(*d);
    }
    return std::nullopt;
}

void track(ResultMesh& result, std::set<MeshId>& made) {
    if (result.mesh()) {
        made.insert(*result.mesh());
    }
}

}  // namespace

// ---- Random Points ----------------------------------------------------------------------

OperatorSpec RandomPointsOperator::spec() const {
    return {Menu::Scene,
            "Random Points",
            "Ctrl+Shift+R",
            OperatorKind::Generator,
            "",
            "Random points in a box, ball, sphere, hemisphere, disc or on a paraboloid"};
}

Panel RandomPointsOperator::panel() const {
    Panel p;
    // The spin box allows more than the cap on purpose: the operator caps with a message.
    p.comboBox(WidgetId(widgets::kPointsDomain), "Domain", names(kPointDomainNames),
               static_cast<std::uint32_t>(_params.domain))
        .intSpinBox(WidgetId(widgets::kPointsCount), "Count", _params.count, 0,
                    kMaxRandomPoints * 10, 10)
        .decimalSpinBox(WidgetId(widgets::kPointsRadius), "Radius", _params.radius, 0.01, 1000.0,
                        0.1, 2)
        .intSpinBox(WidgetId(widgets::kPointsSeed), "Seed", static_cast<std::int64_t>(_params.seed),
                    0, 2147483647)
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

InvokeOutcome RandomPointsOperator::invoke(OperatorContext& context) {
    _result.reset();
    _points.clear();
    generate(context);
    return InvokeOutcome::done();
}

void RandomPointsOperator::widgetChanged(OperatorContext& context, const WidgetEvent& event) {
    switch (event.widget.value()) {
        case widgets::kPointsDomain:
            if (const auto i = index(event); i && *i < kPointDomainNames.size()) {
                _params.domain = static_cast<PointDomain>(*i);
            }
            break;
        case widgets::kPointsCount:
            if (const auto d = number(event)) {
                _params.count =
                    static_cast<std::int64_t>(std::llround(std::clamp(*d, -1e15, 1e15)));
            }
            break;
        case widgets::kPointsRadius:
            if (const auto d = number(event)) {
                _params.radius = *d;
            }
            break;
        case widgets::kPointsSeed:
            if (const auto d = number(event); d && *d >= 0) {
                _params.seed = static_cast<std::uint64_t>(std::min(*d, 1.8e19));
            }
            break;
        default:
            return;
    }
    generate(context);
}

void RandomPointsOperator::generate(OperatorContext& context) {
    const OperatorNotes out = randomPointsInto(_params, _points);
    if (!out.message.empty()) {
        context.warning("Random Points: " + out.message);
        if (_params.count > kMaxRandomPoints) {
            WidgetUpdate update;
            update.value = static_cast<double>(kMaxRandomPoints);
            context.session().updateWidget(id(), WidgetId(widgets::kPointsCount), update);
            _params.count = kMaxRandomPoints;
        }
    }
    _result.show(context.session(), _points.graph());
    track(_result, _made);
    setStatus(context, WidgetId(widgets::kStatus), out.summary);
}

std::set<MeshId> RandomPointsOperator::resultMeshes() const {
    return _made;
}

// ---- Platonic Solid ---------------------------------------------------------------------

OperatorSpec PlatonicSolidOperator::spec() const {
    return {Menu::Scene,
            "Platonic Solid",
            "Ctrl+Shift+P",
            OperatorKind::Generator,
            "",
            "Tetrahedron, cube, octahedron, dodecahedron or icosahedron with exact coordinates"};
}

Panel PlatonicSolidOperator::panel() const {
    Panel p;
    p.comboBox(WidgetId(widgets::kSolidKind), "Solid", names(kPlatonicSolidNames),
               static_cast<std::uint32_t>(_solid))
        .decimalSpinBox(WidgetId(widgets::kSolidScale), "Scale", 1.0, 0.01, 100.0, 0.25, 2)
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

InvokeOutcome PlatonicSolidOperator::invoke(OperatorContext& context) {
    _result.reset();
    generate(context);
    return InvokeOutcome::done();
}

void PlatonicSolidOperator::widgetChanged(OperatorContext& context, const WidgetEvent& event) {
    if (event.widget.value() == widgets::kSolidKind) {
        if (const auto i = index(event); i && *i < kPlatonicSolidNames.size()) {
            _solid = static_cast<PlatonicSolid>(*i);
        }
    } else if (event.widget.value() == widgets::kSolidScale) {
        const auto d = number(event);
        if (!d || *d <= 0.0 || *d > 1e6) {
            context.warning("Platonic Solid: the scale must be a positive number up to 1e6");
            return;
        }
        // The spin box shows two decimals: take what the user sees, exactly (1.1 = 11/10).
        char text[64];
        std::snprintf(text, sizeof text, "%.2f", *d);
        _scale = rational::fromDecimal(text).value_or("1");
        if (_scale == "0") {
            _scale = "1/100";
        }
    } else {
        return;
    }
    generate(context);
}

void PlatonicSolidOperator::generate(OperatorContext& context) {
    auto out = platonicSolidOutput(_solid, _scale);
    if (!out.message.empty()) {
        context.warning("Platonic Solid: " + out.message);
        return;
    }
    _result.setName(context.session(),
                    std::string(kPlatonicSolidNames[static_cast<std::size_t>(_solid)]));
    _result.show(context.session(), out.graph);
    track(_result, _made);
    setStatus(
        context, WidgetId(widgets::kStatus),
        std::string(kPlatonicSolidNames[static_cast<std::size_t>(_solid)]) + ": " + out.summary);
}

std::set<MeshId> PlatonicSolidOperator::resultMeshes() const {
    return _made;
}

}  // namespace nb::ops
