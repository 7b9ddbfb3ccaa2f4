#include "viewer/world/panel_spec.h"

#include <string>

namespace nb::viewer {

const WidgetSpec* findWidget(const WidgetSpec& root, std::uint32_t id) {
    if (root.id == id) {
        return &root;
    }
    if (const auto* box = std::get_if<BoxLayoutSpec>(&root.kind)) {
        for (const WidgetSpec& child : box->children) {
            if (const WidgetSpec* found = findWidget(child, id)) {
                return found;
            }
        }
    }
    return nullptr;
}

WidgetSpec* findWidget(WidgetSpec& root, std::uint32_t id) {
    return const_cast<WidgetSpec*>(findWidget(std::as_const(root), id));
}

void PanelModel::define(PanelSpec panel) {
    const OperatorKey op = panel.op;
    _panels[op] = std::move(panel);
}

void PanelModel::removeSession(SessionId session) {
    for (auto it = _panels.begin(); it != _panels.end();) {
        it = it->first.session == session ? _panels.erase(it) : std::next(it);
    }
}

bool PanelModel::remove(OperatorKey op) {
    return _panels.erase(op) > 0;
}

const PanelSpec* PanelModel::find(OperatorKey op) const {
    auto it = _panels.find(op);
    return it == _panels.end() ? nullptr : &it->second;
}

namespace {

CommandResult wrongKind(const char* expected) {
    return CommandError{ErrorCode::OutOfRange, "value",
                        std::string("this widget takes ") + expected};
}

}  // namespace

CommandResult PanelModel::update(const WidgetUpdate& u) {
    auto it = _panels.find(u.op);
    if (it == _panels.end()) {
        return CommandError{ErrorCode::UnknownId, "op",
                            "operator " + std::to_string(u.op.op) + " has no panel"};
    }
    WidgetSpec* w = findWidget(it->second.root, u.widget);
    if (!w) {
        return CommandError{ErrorCode::UnknownId, "widget",
                            "widget " + std::to_string(u.widget) +
                                " is not in the panel of operator " + std::to_string(u.op.op)};
    }
    // Check everything before changing anything.
    const bool hasValue = !std::holds_alternative<std::monostate>(u.value);
    const bool ranged =
        std::holds_alternative<SpinBoxSpec>(w->kind) || std::holds_alternative<SliderSpec>(w->kind);
    if (hasValue) {
        if (std::holds_alternative<bool>(u.value) &&
            !std::holds_alternative<CheckboxSpec>(w->kind)) {
            return wrongKind("no checked value (not a checkbox)");
        }
        if (std::holds_alternative<double>(u.value) && !ranged) {
            return wrongKind("no number (not a spin box or slider)");
        }
        if (std::holds_alternative<std::uint32_t>(u.value)) {
            const auto* combo = std::get_if<ComboBoxSpec>(&w->kind);
            if (!combo) {
                return wrongKind("no index (not a combo box)");
            }
            const std::size_t items = u.items.empty() ? combo->items.size() : u.items.size();
            if (std::get<std::uint32_t>(u.value) >= items) {
                return CommandError{ErrorCode::OutOfRange, "value.index",
                                    "index " + std::to_string(std::get<std::uint32_t>(u.value)) +
                                        " but the combo box has " + std::to_string(items) +
                                        " items"};
            }
        }
        if (std::holds_alternative<std::string>(u.value) &&
            !std::holds_alternative<LabelSpec>(w->kind) &&
            !std::holds_alternative<FilePathSpec>(w->kind)) {
            return wrongKind("no text (not a label or file path)");
        }
    }
    if ((u.minimum || u.maximum) && !ranged) {
        return CommandError{ErrorCode::OutOfRange, u.minimum ? "minimum" : "maximum",
                            "only spin boxes and sliders have a range"};
    }
    if (!u.items.empty() && !std::holds_alternative<ComboBoxSpec>(w->kind)) {
        return CommandError{ErrorCode::OutOfRange, "items", "only combo boxes have items"};
    }
    if (ranged) {
        // The range after the update must hold the value after the update.
        double value = 0, minimum = 0, maximum = 0;
        std::visit(
            [&](const auto& kind) {
                using T = std::decay_t<decltype(kind)>;
                if constexpr (std::is_same_v<T, SpinBoxSpec> || std::is_same_v<T, SliderSpec>) {
                    value = kind.value;
                    minimum = kind.minimum;
                    maximum = kind.maximum;
                }
            },
            w->kind);
        if (const double* v = std::get_if<double>(&u.value))
            value = *v;
        if (u.minimum)
            minimum = *u.minimum;
        if (u.maximum)
            maximum = *u.maximum;
        if (minimum > maximum) {
            return CommandError{ErrorCode::OutOfRange, u.minimum ? "minimum" : "maximum",
                                "minimum is above maximum"};
        }
        if (value < minimum || value > maximum) {
            return CommandError{
                ErrorCode::OutOfRange,
                std::holds_alternative<double>(u.value) ? "value.number" : "minimum",
                "value " + std::to_string(value) + " is outside [" + std::to_string(minimum) +
                    ", " + std::to_string(maximum) + "]"};
        }
    }

    if (u.disabled) {
        w->disabled = *u.disabled;
    }
    std::visit(
        [&](auto& kind) {
            using T = std::decay_t<decltype(kind)>;
            if constexpr (std::is_same_v<T, CheckboxSpec>) {
                if (auto* v = std::get_if<bool>(&u.value))
                    kind.checked = *v;
            } else if constexpr (std::is_same_v<T, SpinBoxSpec> || std::is_same_v<T, SliderSpec>) {
                if (u.minimum)
                    kind.minimum = *u.minimum;
                if (u.maximum)
                    kind.maximum = *u.maximum;
                if (auto* v = std::get_if<double>(&u.value))
                    kind.value = *v;
            } else if constexpr (std::is_same_v<T, ComboBoxSpec>) {
                if (!u.items.empty()) {
                    kind.items = u.items;
                    if (kind.current >= kind.items.size())
                        kind.current = 0;
                }
                if (auto* v = std::get_if<std::uint32_t>(&u.value))
                    kind.current = *v;
            } else if constexpr (std::is_same_v<T, LabelSpec>) {
                if (auto* v = std::get_if<std::string>(&u.value))
                    kind.text = *v;
            } else if constexpr (std::is_same_v<T, FilePathSpec>) {
                if (auto* v = std::get_if<std::string>(&u.value))
                    kind.path = *v;
            }
        },
        w->kind);
    return std::nullopt;
}

}  // namespace nb::viewer
