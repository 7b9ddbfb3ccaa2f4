// nb::Panel builder and validation.
#include "nb/panel.h"

#include <cmath>
#include <set>
#include <string>
#include <utility>

namespace nb {

namespace {

WidgetSpec makeWidget(WidgetId id, std::string text) {
    WidgetSpec w;
    w.id = id;
    w.text = std::move(text);
    return w;
}

Error invalid(const WidgetSpec& w, const std::string& what) {
    return Error{ErrorCode::InvalidArgument,
                 "panel widget " + std::to_string(w.id.value()) + " (\"" + w.text + "\"): " + what,
                 {},
                 0};
}

bool finite(double v) {
    return std::isfinite(v);
}

Result<void> checkRange(const WidgetSpec& w, double value, double minimum, double maximum,
                        double step) {
    if (!finite(value) || !finite(minimum) || !finite(maximum) || !finite(step)) {
        return invalid(w, "value, minimum, maximum and step must be finite");
    }
    if (minimum > maximum)
        return invalid(w, "minimum is greater than maximum");
    if (value < minimum || value > maximum)
        return invalid(w, "value is outside [minimum, maximum]");
    if (step <= 0.0)
        return invalid(w, "step must be > 0");
    return {};
}

Result<void> validateWidget(const WidgetSpec& w, std::set<std::uint32_t>& ids) {
    if (!w.id.isValid())
        return invalid(w, "the widget id is invalid");
    if (!ids.insert(w.id.value()).second)
        return invalid(w, "the widget id is used twice");
    if (auto* s = std::get_if<SpinBoxSpec>(&w.kind)) {
        if (auto r = checkRange(w, s->value, s->minimum, s->maximum, s->step); !r)
            return r;
        if (!s->decimal && (s->value != std::floor(s->value) || s->step != std::floor(s->step))) {
            return invalid(w, "an integer spin box needs integer value and step");
        }
    } else if (auto* sl = std::get_if<SliderSpec>(&w.kind)) {
        if (auto r = checkRange(w, sl->value, sl->minimum, sl->maximum, sl->step); !r)
            return r;
    } else if (auto* c = std::get_if<ComboBoxSpec>(&w.kind)) {
        if (c->items.empty())
            return invalid(w, "a combo box needs at least one item");
        if (c->current >= c->items.size())
            return invalid(w, "the current index is out of range");
    } else if (auto* f = std::get_if<FilePathSpec>(&w.kind)) {
        for (const std::string& extension : f->extensions) {
            if (extension.size() < 2 || extension[0] != '.' ||
                extension.find_first_of("/ *;()") != std::string::npos)
                return invalid(w, "a file extension looks like \".obj\"");
        }
    } else if (auto* box = std::get_if<BoxSpec>(&w.kind)) {
        for (const WidgetSpec& child : box->children) {
            if (auto r = validateWidget(child, ids); !r)
                return r;
        }
    }
    return {};
}

}  // namespace

Panel::Panel() {
    _root.id = WidgetId{_nextBoxId++};
    _root.kind = BoxSpec{};
}

WidgetSpec* Panel::currentBox() {
    WidgetSpec* box = &_root;
    for (std::size_t index : _openPath)
        box = &std::get<BoxSpec>(box->kind).children[index];
    return box;
}

Panel& Panel::add(WidgetSpec widget) {
    std::get<BoxSpec>(currentBox()->kind).children.push_back(std::move(widget));
    return *this;
}

Panel& Panel::button(WidgetId id, std::string text) {
    WidgetSpec w = makeWidget(id, std::move(text));
    w.kind = ButtonSpec{};
    return add(std::move(w));
}

Panel& Panel::checkbox(WidgetId id, std::string text, bool checked) {
    WidgetSpec w = makeWidget(id, std::move(text));
    w.kind = CheckboxSpec{checked};
    return add(std::move(w));
}

Panel& Panel::intSpinBox(WidgetId id, std::string text, std::int64_t value, std::int64_t minimum,
                         std::int64_t maximum, std::int64_t step, bool progressBar) {
    WidgetSpec w = makeWidget(id, std::move(text));
    w.kind = SpinBoxSpec{false,
                         static_cast<double>(value),
                         static_cast<double>(minimum),
                         static_cast<double>(maximum),
                         static_cast<double>(step),
                         0,
                         progressBar};
    return add(std::move(w));
}

Panel& Panel::decimalSpinBox(WidgetId id, std::string text, double value, double minimum,
                             double maximum, double step, std::uint32_t decimals,
                             bool progressBar) {
    WidgetSpec w = makeWidget(id, std::move(text));
    w.kind = SpinBoxSpec{true, value, minimum, maximum, step, decimals, progressBar};
    return add(std::move(w));
}

Panel& Panel::slider(WidgetId id, std::string text, double value, double minimum, double maximum,
                     double step, Orientation orientation) {
    WidgetSpec w = makeWidget(id, std::move(text));
    w.kind = SliderSpec{value, minimum, maximum, step, orientation};
    return add(std::move(w));
}

Panel& Panel::comboBox(WidgetId id, std::string text, std::vector<std::string> items,
                       std::uint32_t current) {
    WidgetSpec w = makeWidget(id, std::move(text));
    w.kind = ComboBoxSpec{std::move(items), current};
    return add(std::move(w));
}

Panel& Panel::label(WidgetId id, std::string text) {
    WidgetSpec w = makeWidget(id, {});
    w.kind = LabelSpec{std::move(text)};
    return add(std::move(w));
}

Panel& Panel::filePath(WidgetId id, std::string text, FileDialogMode mode,
                       std::vector<std::string> extensions, std::string path) {
    WidgetSpec w = makeWidget(id, std::move(text));
    w.kind = FilePathSpec{std::move(path), mode, std::move(extensions)};
    return add(std::move(w));
}

Panel& Panel::tooltip(std::string text) {
    auto& children = std::get<BoxSpec>(currentBox()->kind).children;
    if (!children.empty())
        children.back().tooltip = std::move(text);
    return *this;
}

Panel& Panel::disabled(bool isDisabled) {
    auto& children = std::get<BoxSpec>(currentBox()->kind).children;
    if (!children.empty())
        children.back().disabled = isDisabled;
    return *this;
}

Panel& Panel::beginBox(Orientation orientation) {
    WidgetSpec w;
    w.id = WidgetId{_nextBoxId++};
    w.kind = BoxSpec{orientation, {}};
    auto& children = std::get<BoxSpec>(currentBox()->kind).children;
    children.push_back(std::move(w));
    _openPath.push_back(children.size() - 1);
    return *this;
}

Panel& Panel::endBox() {
    if (_openPath.empty()) {
        throw Exception(Error{ErrorCode::InvalidArgument, "Panel::endBox without beginBox", {}, 0});
    }
    _openPath.pop_back();
    return *this;
}

Result<void> Panel::validate() const {
    if (!_openPath.empty()) {
        return Error{ErrorCode::InvalidArgument,
                     "panel has " + std::to_string(_openPath.size()) + " unclosed box(es)",
                     {},
                     0};
    }
    std::set<std::uint32_t> ids;
    return validateWidget(_root, ids);
}

}  // namespace nb
